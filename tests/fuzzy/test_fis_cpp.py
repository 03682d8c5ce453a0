"""MATLAB .fis import checked against fuzzylite's C++ library (Debian's ``fuzzylite``).

The MATLAB-origin examples are converted FLL -> .fis by the C++ tool, read by our .fis
importer and evaluated on the example tables' inputs. Compared like with like:
- against the C++ tool's own tables, at its centroid resolution (100) and with its
  tolerance (fuzzylite 6.0 drops rule activations within 1e-6 of zero);
- against pyfuzzylite's tables, at pyfuzzylite's resolution (1000).
"""

import subprocess

import numpy as np
import pytest

from fuzzyacc.fuzzy import FormatError, fis

MATLAB_EXAMPLES = [
    "mamdani/matlab/mam21",
    "mamdani/matlab/mam22",
    "mamdani/matlab/shower",
    "mamdani/matlab/tank",
    "mamdani/matlab/tank2",
    "mamdani/matlab/tipper",
    "mamdani/matlab/tipper1",
    "takagi_sugeno/matlab/fpeaks",
    "takagi_sugeno/matlab/invkine1",
    "takagi_sugeno/matlab/invkine2",
    "takagi_sugeno/matlab/membrn1",
    "takagi_sugeno/matlab/membrn2",
    "takagi_sugeno/matlab/slbb",
    "takagi_sugeno/matlab/slcp",
    "takagi_sugeno/matlab/slcp1",
    "takagi_sugeno/matlab/slcpp1",
    "takagi_sugeno/matlab/sltbu_fl",
    "takagi_sugeno/matlab/sugeno1",
    "takagi_sugeno/matlab/tanksg",
    "takagi_sugeno/matlab/tippersg",
]


def cpp(tool, *args):
    subprocess.run([tool, *args], check=True, capture_output=True, timeout=120)


def rel_err(engine, got, want):
    span = np.array([o.range[1] - o.range[0] for o in engine.outputs])
    d = np.where(np.isnan(got) & np.isnan(want), 0.0, np.abs(got - want)) / span
    return np.where(np.isnan(d), np.inf, d).max()


@pytest.mark.parametrize("name", MATLAB_EXAMPLES)
def test_fis_from_cpp_reproduces_tables(name, fuzzylite_examples, fuzzylite_tool, tmp_path):
    src = fuzzylite_examples / f"{name}.fll"
    table_in = fuzzylite_examples / f"{name}.fld"
    fis_path = tmp_path / "x.fis"
    cpp_table = tmp_path / "cpp.fld"
    cpp(
        fuzzylite_tool,
        "-i",
        str(src),
        "-if",
        "fll",
        "-o",
        str(fis_path),
        "-of",
        "fis",
        "-decimals",
        "9",
    )
    cpp(
        fuzzylite_tool,
        "-i",
        str(src),
        "-if",
        "fll",
        "-o",
        str(cpp_table),
        "-of",
        "fld",
        "-d",
        str(table_in),
        "-decimals",
        "9",
    )
    ours_100 = fis.read(fis_path, resolution=100).with_blocks(threshold=1e-6)
    n = len(ours_100.inputs)
    table = np.loadtxt(cpp_table, skiprows=1, ndmin=2)
    assert rel_err(ours_100, ours_100(table[:, :n]), table[:, n:]) <= 1e-6
    ours_1000 = fis.read(fis_path, resolution=1000)
    py_table = np.loadtxt(table_in, skiprows=1, ndmin=2)
    assert rel_err(ours_1000, ours_1000(py_table[:, :n]), py_table[:, n:]) <= 1e-6


def test_juggler_is_refused_for_its_duplicate_names(fuzzylite_examples, fuzzylite_tool, tmp_path):
    out = tmp_path / "j.fis"
    cpp(
        fuzzylite_tool,
        "-i",
        str(fuzzylite_examples / "takagi_sugeno/matlab/juggler.fll"),
        "-if",
        "fll",
        "-o",
        str(out),
        "-of",
        "fis",
    )
    with pytest.raises(FormatError, match="duplicate membership function name"):
        fis.read(out)

"""A feature whose extra is not installed says which extra to install, in one line."""

from __future__ import annotations

import sys

import pytest

from fuzzyacc.cli import main
from fuzzyacc.errors import MissingExtra, has_module, require


@pytest.fixture
def without(monkeypatch):
    """Make modules unimportable for one test (as if their extra were not installed)."""

    def block(*modules):
        for m in modules:
            monkeypatch.setitem(sys.modules, m, None)

    return block


def test_require_names_the_extra():
    with pytest.raises(MissingExtra, match=r"the thing needs no_such_module_x, which is not "
                       r"installed: pip install 'fuzzyacc\[mpc\]'"):  # fmt: skip
        require("no_such_module_x.sub", "mpc", "the thing")
    assert require("json", "mpc", "json").dumps(1) == "1"


def test_a_blocked_module_is_not_there(without):
    assert has_module("json")
    without("json")
    assert not has_module("json")


def test_the_mpc_without_its_extra(without, capsys):
    without("osqp")
    assert main(["run", "paper-fc-cutin", "--controller", "mpc"]) == 2
    err = capsys.readouterr().err
    assert "the mpc controller needs osqp" in err and "pip install 'fuzzyacc[mpc]'" in err
    assert main(["list", "controllers"]) == 0
    assert (
        "mpc        an openpilot-style longitudinal MPC (needs: pip install 'fuzzyacc[mpc]')"
        in (capsys.readouterr().out)
    )
    from fuzzyacc.cli.suite import _controller_list

    assert "mpc" not in _controller_list(None) and "fuzzy-pid" in _controller_list(None)
    with pytest.raises(Exception, match=r"mpc needs the mpc extra"):
        _controller_list("pid,mpc")


def test_a_sweep_without_its_extra(without, tmp_path, capsys):
    sweep = tmp_path / "s.yaml"
    sweep.write_text("base: paper-fc-cutin\nsamples: 2\nparameters:\n"
                     "  scenario.host.speed_kmh: {min: 70, max: 80}\n")  # fmt: skip
    without("pyarrow")
    assert main(["sweep", str(sweep), "--out", str(tmp_path / "s.parquet")]) == 2
    assert "needs pyarrow, which is not installed: pip install 'fuzzyacc[scale]'" in (
        capsys.readouterr().err
    )
    assert not (tmp_path / "s.parquet").exists()
    without("distributed")
    assert main(["sweep", str(sweep), "--out", str(tmp_path / "s.parquet"), "--workers", "2"]) == 2
    assert "pip install 'fuzzyacc[scale]'" in capsys.readouterr().err


def test_fmu_export_without_its_extra(without, tmp_path, capsys):
    without("pythonfmu", "pythonfmu.builder")
    assert main(["fmu", "export", "vehicle", "--out", str(tmp_path / "car.fmu")]) == 2
    assert "pip install 'fuzzyacc[fmi]'" in capsys.readouterr().err


def test_a_tune_without_its_extra(without, tmp_path, capsys):
    tune = tmp_path / "t.yaml"
    tune.write_text("parameters: {floor_jerk: {min: 2, max: 3}}\n"
                    "train: {scenarios: [paper-fc-cutin]}\n"
                    "objectives: {rms_jerk: 1}\n")  # fmt: skip
    without("cma")
    assert main(["tune", str(tune), "--out", str(tmp_path / "out")]) == 2
    assert "needs cma, which is not installed: pip install 'fuzzyacc[tune]'" in (
        capsys.readouterr().err
    )
    assert not (tmp_path / "out").exists()

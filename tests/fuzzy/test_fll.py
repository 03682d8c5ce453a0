"""FLL reading and writing."""

import math

import numpy as np
import pytest

from fuzzyacc.fuzzy import FormatError, fll
from fuzzyacc.fuzzy.io import builtin_engine

SIMPLE = """Engine: dimmer
InputVariable: Ambient
  enabled: true
  range: 0.000 1.000
  lock-range: false
  term: DARK Triangle 0.000 0.250 0.500
  term: MEDIUM Triangle 0.250 0.500 0.750
  term: BRIGHT Triangle 0.500 0.750 1.000
OutputVariable: Power
  enabled: true
  range: 0.000 1.000
  lock-range: false
  aggregation: Maximum
  defuzzifier: Centroid 200
  default: nan
  lock-previous: false
  term: LOW Triangle 0.000 0.250 0.500
  term: MEDIUM Triangle 0.250 0.500 0.750
  term: HIGH Triangle 0.500 0.750 1.000 0.8
RuleBlock: main
  enabled: true
  conjunction: none
  disjunction: none
  implication: Minimum
  activation: General
  rule: if Ambient is DARK then Power is HIGH
  rule: if Ambient is MEDIUM then Power is MEDIUM
  rule: if Ambient is BRIGHT then Power is LOW with 0.5
"""


def test_reads_fields():
    e = fll.loads(SIMPLE)
    out = e.outputs[0]
    assert out.resolution is None and out.aggregation == "Maximum"
    assert out.terms["HIGH"].height == 0.8 and math.isnan(out.default)
    assert e.rules[2].weight == 0.5 and not e.inputs[0].clamp
    assert fll.loads(SIMPLE, resolution="file").outputs[0].resolution == 200
    assert fll.loads(SIMPLE, resolution=50).outputs[0].resolution == 50


@pytest.mark.parametrize("engine", [fll.loads(SIMPLE, resolution="file"), builtin_engine("cc-liu")])
def test_round_trip(engine):
    # an exact engine is written without a resolution; read it back as exact
    res = "file" if any(o.resolution for o in engine.outputs) else None
    again = fll.loads(fll.dumps(engine), resolution=res)
    assert fll.dumps(again) == fll.dumps(engine)
    x = np.random.default_rng(0).uniform(-1, 3, (200, len(engine.inputs)))
    np.testing.assert_array_equal(again(x), engine(x))


@pytest.mark.parametrize(
    ("replace", "message"),
    [
        (("Triangle 0.000 0.250 0.500", "Triangle 0.500 0.250 0.000"), r":6: term 'DARK'"),
        (("Triangle 0.000 0.250 0.500", "Wobble 1 2"), r":6: term 'DARK': unknown term type"),
        (("Triangle 0.000 0.250 0.500", "Function x*x"), "Function terms are not supported"),
        (("range: 0.000 1.000", "range: 0.000"), r":4: range"),
        (("lock-range: false", "lock-range: maybe"), r":5: lock-range: expected true or false"),
        (("aggregation: Maximum", "aggregation: Median"), "unknown S-norm 'Median'"),
        (("then Power is HIGH", "then Power is HUGE"), "output 'Power' has no term 'HUGE'"),
        (("activation: General", "activation: Highest 2"), "only General activation"),
        (
            (
                "  enabled: true\n  range: 0.000 1.000\n  lock-range: false\n  aggregation",
                "  colour: red\n  range: 0.000 1.000\n  lock-range: false\n  aggregation",
            ),
            "unknown key 'colour'",
        ),
    ],
)
def test_errors_name_file_and_line(replace, message):
    with pytest.raises(FormatError, match=message) as err:
        fll.loads(SIMPLE.replace(*replace, 1), "engine.fll")
    assert str(err.value).startswith("engine.fll")


def test_binary_file_is_refused(tmp_path):
    p = tmp_path / "junk.fll"
    p.write_bytes(bytes(range(256)))
    with pytest.raises(FormatError, match="not a text file"):
        fll.read(p)


def test_oversized_file_is_refused_before_reading(tmp_path):
    p = tmp_path / "huge.fll"
    with open(p, "wb") as f:
        f.truncate(50 * 1024 * 1024)  # 50 MiB, sparse: nothing is written
    with pytest.raises(FormatError, match=r"huge\.fll: file is 50 MiB"):
        fll.read(p)

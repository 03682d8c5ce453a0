"""Reading parameter files: what the loader refuses, what the shared number types hold."""

from __future__ import annotations

import math

import pytest
from pydantic import BaseModel

from fuzzyacc.errors import FormatError
from fuzzyacc.validate import STRICT, Limit, Real, load_yaml, validate


def test_a_key_given_twice_is_refused_with_its_line():
    with pytest.raises(FormatError, match=r"f.yaml:3: key 'b' given twice"):
        load_yaml("a: 1\nb: 2\nb: 3\n", "f.yaml")


def test_a_merge_may_be_overridden():
    doc = load_yaml("base: &b {x: 1, y: 2}\nthis:\n  <<: *b\n  y: 3\n", "f.yaml")
    assert doc["this"] == {"x": 1, "y": 3}


def test_exponents_are_numbers_as_in_yaml_1_2():
    doc = load_yaml("a: 1e6\nb: -2E-3\nc: 1.5e3\nd: .5e2\ne: 12\nf: '1e6'\n", "f.yaml")
    assert doc == {"a": 1e6, "b": -2e-3, "c": 1.5e3, "d": 50.0, "e": 12, "f": "1e6"}
    assert isinstance(doc["e"], int)


@pytest.mark.parametrize(
    "text, message",
    [
        ("a: !!binary aGVsbG8=\n", "!!binary is not accepted"),
        ("a: {b: [1, .nan]}\n", "a.b[1]: NaN is not accepted"),
        ("a: " + "[" * 5000 + "]" * 5000 + "\n", "nested too deeply"),
        (
            "a: &a [1, 1, 1, 1]\n"
            + "".join(
                f"x{k}: &x{k} [" + ", ".join([f"*{'a' if k == 0 else f'x{k - 1}'}"] * 10) + "]\n"
                for k in range(6)
            ),
            "expands to more than 1,000,000 values",
        ),
    ],
)
def test_what_the_loader_refuses(text, message):
    with pytest.raises(FormatError, match=message.replace("[", r"\[").replace("]", r"\]")):
        load_yaml(text, "f.yaml")


def test_an_alias_within_the_bound_is_read():
    doc = load_yaml("a: &a [1, 2]\nb: *a\n", "f.yaml")
    assert doc == {"a": [1, 2], "b": [1, 2]}


class _Model(BaseModel):
    model_config = STRICT
    x: Real
    limit: Limit = math.inf
    plain: float = 0.0


@pytest.mark.parametrize(
    "data, message",
    [
        ({"x": True}, "x: Input should be a valid number, got True"),
        ({"x": "1"}, "x: Input should be a valid number, got '1'"),
        ({"x": math.inf}, "x: Input should be a finite number"),
        ({"x": 1, "limit": math.nan}, "limit: must be a number, not NaN"),
        ({"x": 1, "plain": math.nan}, "plain: Input should be a finite number"),
        ({"x": 1, "extra": 1}, "extra: unknown key"),
    ],
)
def test_numbers_are_numbers_and_finite(data, message):
    with pytest.raises(FormatError, match=message):
        validate(_Model, data, "f.yaml")


def test_integers_count_as_reals_and_a_limit_may_be_open():
    got = validate(_Model, {"x": 2, "limit": -math.inf}, "f.yaml")
    assert got.x == 2.0 and got.limit == -math.inf

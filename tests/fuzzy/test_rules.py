"""Rule parsing."""

import pytest

from fuzzyacc.fuzzy import FuzzyError, parse_rule
from fuzzyacc.fuzzy.rules import Connective, Proposition


def test_parse_and_text_round_trip():
    text = "if E2 is NB and Vr is not very PS then Kp is PB and Ki is NS with 0.5"
    rule = parse_rule(text)
    assert rule.weight == 0.5
    assert rule.consequents == (Proposition("Kp", "PB"), Proposition("Ki", "NS"))
    assert rule.propositions()[1] == Proposition("Vr", "PS", ("not", "very"))
    assert parse_rule(rule.text()) == rule


def test_and_binds_tighter_than_or_and_parentheses_override():
    r = parse_rule("if a is X or b is Y and c is Z then o is W")
    assert isinstance(r.antecedent, Connective) and r.antecedent.op == "or"
    assert r.antecedent.right.op == "and"
    r2 = parse_rule("if (a is X or b is Y) and c is Z then o is W")
    assert r2.antecedent.op == "and" and r2.antecedent.left.op == "or"
    assert parse_rule(r2.text()) == r2


def test_any_hedge_needs_no_term():
    r = parse_rule("if a is any then o is W")
    assert r.propositions()[0] == Proposition("a", "", ("any",))


@pytest.mark.parametrize(
    "text",
    [
        "E2 is NB then Kp is PB",
        "if E2 is then Kp is PB",
        "if E2 NB then Kp is PB",
        "if E2 is NB then Kp is PB with 2",
        "if E2 is NB then Kp is PB with x",
        "if E2 is NB then Kp is PB extra",
        "if (E2 is NB then Kp is PB",
    ],
)
def test_bad_rules_name_the_problem(text):
    with pytest.raises(FuzzyError, match="rule '"):
        parse_rule(text)

"""Rules in the usual text form, parsed into a small syntax tree.

``if E2 is NB and Vr is not PS then Kp is PB and Ki is NS with 0.5``

Antecedents combine propositions with ``and``/``or`` and parentheses; ``and`` binds
tighter than ``or``. Hedges (``not``, ``very``, ``somewhat``, ``extremely``, ``seldom``,
``any``) stand between ``is`` and the term and apply right to left, nearest the term
first. Consequents are propositions joined by ``and``; ``with W`` sets the rule weight.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from .errors import FuzzyError
from .hedges import HEDGES


@dataclass(frozen=True)
class Proposition:
    """``variable is [hedges] term``."""

    variable: str
    term: str
    hedges: tuple[str, ...] = ()

    def text(self) -> str:
        return " ".join([self.variable, "is", *self.hedges, self.term])


@dataclass(frozen=True)
class Connective:
    """``left and right`` or ``left or right``."""

    op: str
    left: Proposition | Connective
    right: Proposition | Connective


Antecedent = Proposition | Connective


@dataclass(frozen=True)
class Rule:
    """One rule: an antecedent, its consequents and a weight in [0, 1]."""

    antecedent: Antecedent
    consequents: tuple[Proposition, ...]
    weight: float = 1.0

    def text(self) -> str:
        out = f"if {_antecedent_text(self.antecedent)} then " + " and ".join(
            c.text() for c in self.consequents
        )
        return out if self.weight == 1.0 else f"{out} with {self.weight:g}"

    def propositions(self) -> list[Proposition]:
        """Antecedent propositions in reading order."""
        return _flatten(self.antecedent)

    def connectives(self) -> set[str]:
        return _ops(self.antecedent)


def _antecedent_text(node: Antecedent, parent: str | None = None) -> str:
    if isinstance(node, Proposition):
        return node.text()
    s = f"{_antecedent_text(node.left, node.op)} {node.op} {_antecedent_text(node.right, node.op)}"
    return f"({s})" if parent is not None and parent != node.op else s


def _flatten(node: Antecedent) -> list[Proposition]:
    if isinstance(node, Proposition):
        return [node]
    return _flatten(node.left) + _flatten(node.right)


def _ops(node: Antecedent) -> set[str]:
    if isinstance(node, Proposition):
        return set()
    return {node.op} | _ops(node.left) | _ops(node.right)


_TOKEN = re.compile(r"\(|\)|[^\s()]+")


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.tokens = _TOKEN.findall(text)
        self.i = 0

    def fail(self, what: str):
        got = self.tokens[self.i] if self.i < len(self.tokens) else "end of rule"
        raise FuzzyError(f"rule '{self.text}': expected {what}, got '{got}'")

    def peek(self) -> str | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self, word: str | None = None) -> str:
        tok = self.peek()
        if tok is None or (word is not None and tok != word):
            self.fail(f"'{word}'" if word else "a word")
        self.i += 1
        return tok

    def proposition(self) -> Proposition:
        var = self.take()
        if var in ("and", "or", "then", "with", "is", "(", ")"):
            self.fail("a variable name")
        self.take("is")
        hedges = []
        while self.peek() in HEDGES:
            hedges.append(self.take())
        if hedges and hedges[-1] == "any":
            return Proposition(var, "", tuple(hedges))
        term = self.take()
        if term in ("and", "or", "then", "with", "(", ")"):
            self.fail("a term name")
        return Proposition(var, term, tuple(hedges))

    def atom(self) -> Antecedent:
        if self.peek() == "(":
            self.take("(")
            node = self.disjunction()
            self.take(")")
            return node
        return self.proposition()

    def conjunction(self) -> Antecedent:
        node = self.atom()
        while self.peek() == "and":
            self.take()
            node = Connective("and", node, self.atom())
        return node

    def disjunction(self) -> Antecedent:
        node = self.conjunction()
        while self.peek() == "or":
            self.take()
            node = Connective("or", node, self.conjunction())
        return node

    def rule(self) -> Rule:
        self.take("if")
        antecedent = self.disjunction()
        self.take("then")
        consequents = [self.proposition()]
        while self.peek() == "and":
            self.take()
            consequents.append(self.proposition())
        weight = 1.0
        if self.peek() == "with":
            self.take()
            tok = self.take()
            try:
                weight = float(tok)
            except ValueError:
                raise FuzzyError(f"rule '{self.text}': weight '{tok}' is not a number") from None
            if not 0.0 <= weight <= 1.0:
                raise FuzzyError(f"rule '{self.text}': weight must be in [0, 1], got {weight}")
        if self.peek() is not None:
            self.fail("end of rule")
        return Rule(antecedent, tuple(consequents), weight)


def parse_rule(text: str) -> Rule:
    """Parse one rule from text."""
    return _Parser(text.strip()).rule()

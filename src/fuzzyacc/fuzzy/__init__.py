"""Fuzzy inference: terms, rules, Mamdani and Takagi-Sugeno engines, file formats.

This layer knows nothing of cars. See ``docs/fuzzy.md`` for the method and conventions.
"""

from . import mf
from .engine import Engine
from .errors import FormatError, FuzzyError
from .rules import Proposition, Rule, parse_rule
from .terms import TERM_TYPES, Term, make_term
from .variables import InputVariable, OutputVariable, RuleBlock

__all__ = [
    "TERM_TYPES",
    "Engine",
    "FormatError",
    "FuzzyError",
    "InputVariable",
    "OutputVariable",
    "Proposition",
    "Rule",
    "RuleBlock",
    "Term",
    "make_term",
    "mf",
    "parse_rule",
]

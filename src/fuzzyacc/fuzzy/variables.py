"""Linguistic variables and rule blocks: the parts an engine is made of."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .errors import FuzzyError
from .norms import snorm_name, tnorm_name
from .rules import Rule, parse_rule
from .terms import Constant, Linear, Term

#: Defuzzifier names: canonical short name <- accepted spellings (fuzzylite, MATLAB).
DEFUZZIFIERS = {
    "centroid": "centroid",
    "Centroid": "centroid",
    "bisector": "bisector",
    "Bisector": "bisector",
    "mom": "mom",
    "MeanOfMaximum": "mom",
    "som": "som",
    "SmallestOfMaximum": "som",
    "lom": "lom",
    "LargestOfMaximum": "lom",
    "wtaver": "wtaver",
    "WeightedAverage": "wtaver",
    "wtsum": "wtsum",
    "WeightedSum": "wtsum",
}
#: the finest numeric defuzzification: points per output universe (the cost of an
#: evaluation grows with it, per row)
MAX_RESOLUTION = 10_000_000
INTEGRAL = ("centroid", "bisector", "mom", "som", "lom")


def _set(obj, name: str, value) -> None:
    """Normalise a field of a frozen dataclass during its own validation."""
    object.__setattr__(obj, name, value)


def _check_range(name: str, rng) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in rng)
    except (TypeError, ValueError):
        raise FuzzyError(f"variable '{name}': range must be two numbers, got {rng!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
        raise FuzzyError(f"variable '{name}': range must be finite with min < max, got {rng!r}")
    return lo, hi


def _check_terms(name: str, terms, allow_empty: bool = False) -> dict[str, Term]:
    terms = dict(terms)
    if not terms and not allow_empty:
        raise FuzzyError(f"variable '{name}' has no terms")
    for tname, term in terms.items():
        if not isinstance(term, Term):
            raise FuzzyError(f"variable '{name}': term '{tname}' is not a Term: {term!r}")
    return terms


@dataclass(frozen=True)
class InputVariable:
    """An input on the universe ``range`` (min, max).

    With ``clamp`` (the default) a value outside the universe is moved to its nearest
    end before fuzzification, so the outermost terms hold their edge value.
    """

    name: str
    range: tuple[float, float]
    terms: dict[str, Term]
    clamp: bool = True
    description: str = ""
    enabled: bool = True

    def __post_init__(self):
        _set(self, "range", _check_range(self.name, self.range))
        # an input without terms is legal: Linear consequents may still read it
        _set(self, "terms", _check_terms(self.name, self.terms, allow_empty=True))
        for tname, term in self.terms.items():
            if isinstance(term, Constant | Linear):
                raise FuzzyError(
                    f"input '{self.name}': term '{tname}' is a {term.kind}, "
                    "which is only valid in a Takagi-Sugeno output"
                )


@dataclass(frozen=True)
class OutputVariable:
    """An output on the universe ``range`` with its defuzzification settings.

    ``resolution=None`` asks for the exact result (see :mod:`fuzzyacc.fuzzy.defuzz`); an
    integer asks for fuzzylite's midpoint rule on that many cells. ``default`` is the
    value when no rule fires; ``lock_previous`` keeps the previous value instead;
    ``lock_range`` clips the result to the universe.
    """

    name: str
    range: tuple[float, float]
    terms: dict[str, Term]
    defuzzifier: str = "centroid"
    aggregation: str | None = "Maximum"
    resolution: int | None = None
    default: float = math.nan
    lock_previous: bool = False
    lock_range: bool = False
    description: str = ""
    enabled: bool = True

    def __post_init__(self):
        _set(self, "range", _check_range(self.name, self.range))
        _set(self, "terms", _check_terms(self.name, self.terms))
        if self.defuzzifier not in DEFUZZIFIERS:
            raise FuzzyError(
                f"output '{self.name}': unknown defuzzifier '{self.defuzzifier}'; "
                f"expected one of {', '.join(sorted(set(DEFUZZIFIERS.values())))}"
            )
        _set(self, "defuzzifier", DEFUZZIFIERS[self.defuzzifier])
        _set(self, "aggregation", snorm_name(self.aggregation))
        if self.resolution is not None and not 1 <= int(self.resolution) <= MAX_RESOLUTION:
            raise FuzzyError(
                f"output '{self.name}': resolution must be 1 to {MAX_RESOLUTION:,}, "
                f"got {self.resolution}"
            )
        sugeno = [isinstance(t, Constant | Linear) for t in self.terms.values()]
        if self.is_weighted:
            if not all(sugeno):
                raise FuzzyError(
                    f"output '{self.name}': weighted defuzzification needs Constant or Linear "
                    "terms (Tsukamoto outputs are not supported)"
                )
        else:
            if self.aggregation is None:
                raise FuzzyError(
                    f"output '{self.name}': an integral defuzzifier needs an aggregation"
                )
            if any(sugeno):
                raise FuzzyError(
                    f"output '{self.name}': Constant/Linear terms need a weighted defuzzifier"
                )

    @property
    def is_weighted(self) -> bool:
        return self.defuzzifier in ("wtaver", "wtsum")


@dataclass(frozen=True)
class RuleBlock:
    """Rules sharing one conjunction (AND), disjunction (OR) and implication."""

    rules: tuple[Rule, ...]
    conjunction: str | None = "Minimum"
    disjunction: str | None = "Maximum"
    implication: str | None = "Minimum"
    name: str = ""
    description: str = ""
    enabled: bool = True
    activation: str = "General"
    #: Rule degrees at or below this count as zero. fuzzylite's C++ library (6.0) drops
    #: activations within its tolerance 1e-6 of zero; set 1e-6 to reproduce it.
    threshold: float = 0.0

    def __post_init__(self):
        _set(self, "rules", tuple(parse_rule(r) if isinstance(r, str) else r for r in self.rules))
        _set(self, "conjunction", tnorm_name(self.conjunction))
        _set(self, "disjunction", snorm_name(self.disjunction))
        _set(self, "implication", tnorm_name(self.implication))
        if self.activation != "General":
            raise FuzzyError(f"rule block '{self.name}': only General activation is supported")
        for rule in self.rules:
            ops = rule.connectives()
            if "and" in ops and self.conjunction is None:
                raise FuzzyError(
                    f"rule '{rule.text()}' uses 'and' but the block has no conjunction"
                )
            if "or" in ops and self.disjunction is None:
                raise FuzzyError(f"rule '{rule.text()}' uses 'or' but the block has no disjunction")


@dataclass
class _Activation:
    """One consequent of one fired rule: term, degree per sample, implication."""

    term: str
    degree: object
    implication: str | None = field(default=None)

"""fuzzyacc's own engine file: YAML, with rule tables a person can edit.

See ``docs/fuzzy.md`` for the format. Terms are written ``[shape, p1, p2, ...]`` with a
MATLAB name (``trimf``, ``gaussmf``, ...) and MATLAB's parameter order, or an FLL name
(``Triangle``, ``Gaussian``, ...) and fuzzylite's order. Rules come as a list of rule
texts, as tables (row variable x column variable, one cell of output terms), or both.
The file is read with a safe loader: nothing in it is executed.
"""

from __future__ import annotations

import math
from pathlib import Path

import yaml

from ..errors import FormatError as BaseFormatError
from ..files import read_text
from ..validate import load_yaml
from . import mf
from .engine import Engine
from .errors import FormatError, FuzzyError
from .rules import Connective, Proposition, Rule, parse_rule
from .terms import TERM_TYPES, Term, make_term
from .variables import InputVariable, OutputVariable, RuleBlock

_TOP = {
    "name",
    "description",
    "conjunction",
    "disjunction",
    "implication",
    "aggregation",
    "defuzzifier",
    "resolution",
    "default",
    "inputs",
    "outputs",
    "rules",
    "table",
    "tables",
}
_INPUT = {"range", "terms", "clamp", "description"}
_OUTPUT = {
    "range",
    "terms",
    "defuzzifier",
    "aggregation",
    "resolution",
    "default",
    "lock_range",
    "lock_previous",
    "description",
}
_TABLE = {"rows", "columns", "outputs", "column_terms", "cells"}


class _Reader:
    def __init__(self, path):
        self.path = path

    def fail(self, where: str, message: str):
        raise FormatError(self.path, None, f"{where}: {message}")

    def mapping(self, value, where: str, allowed: set[str]) -> dict:
        if not isinstance(value, dict):
            self.fail(where, f"must be a mapping, got {type(value).__name__}")
        unknown = sorted(set(map(str, value)) - allowed)
        if unknown:
            self.fail(where, f"unknown key '{unknown[0]}' (allowed: {', '.join(sorted(allowed))})")
        return value

    def number(self, value, where: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            if isinstance(value, str) and value.strip().lower() in ("nan", "inf", "-inf"):
                return float(value)
            self.fail(where, f"must be a number, got {value!r}")
        return float(value)

    def term(self, value, where: str) -> Term:
        if not isinstance(value, list) or not value or not isinstance(value[0], str):
            self.fail(where, f"must be [shape, parameters...], got {value!r}")
        shape, params = (
            value[0],
            [self.number(p, f"{where}[{i + 1}]") for i, p in enumerate(value[1:])],
        )
        try:
            if shape in mf.MATLAB:
                return mf.MATLAB[shape](params)
            if shape in TERM_TYPES:
                return make_term(shape, params)
        except FuzzyError as err:
            self.fail(where, str(err))
        self.fail(where, f"unknown shape '{shape}'")

    def terms(self, value, where: str) -> dict[str, Term]:
        if not isinstance(value, dict) or not value:
            self.fail(where, "must be a non-empty mapping of term name to [shape, params...]")
        return {str(k): self.term(v, f"{where}.{k}") for k, v in value.items()}

    def range(self, value, where: str) -> tuple[float, float]:
        if not isinstance(value, list) or len(value) != 2:
            self.fail(where, f"must be [min, max], got {value!r}")
        lo, hi = (self.number(v, f"{where}[{i}]") for i, v in enumerate(value))
        if not lo < hi:
            self.fail(where, f"min must be below max, got [{lo:g}, {hi:g}]")
        return lo, hi


def _table_rules(r: _Reader, table, where: str, inputs, outputs) -> list[Rule]:
    t = r.mapping(table, where, _TABLE)
    for key in ("rows", "columns", "outputs", "cells"):
        if key not in t:
            r.fail(where, f"missing '{key}'")
    row_var, col_var = str(t["rows"]), str(t["columns"])
    for key, var in (("rows", row_var), ("columns", col_var)):
        if var not in inputs:
            r.fail(f"{where}.{key}", f"no input '{var}'")
    outs = t["outputs"]
    if not isinstance(outs, list) or not all(str(o) in outputs for o in outs):
        r.fail(f"{where}.outputs", f"must list outputs among {sorted(outputs)}, got {outs!r}")
    col_terms = [str(c) for c in t.get("column_terms", list(inputs[col_var].terms))]
    cells = t["cells"]
    if not isinstance(cells, dict):
        r.fail(f"{where}.cells", "must map each row term to a list of cells")
    rules = []
    for row_term, row in cells.items():
        cw = f"{where}.cells.{row_term}"
        if str(row_term) not in inputs[row_var].terms:
            r.fail(cw, f"input '{row_var}' has no term '{row_term}'")
        if not isinstance(row, list) or len(row) != len(col_terms):
            r.fail(cw, f"must be a list of {len(col_terms)} cells, got {row!r}")
        for j, cell in enumerate(row):
            words = str(cell).replace(",", " ").split()
            if words == ["-"]:
                continue  # no rule for this cell
            if len(words) != len(outs):
                r.fail(
                    f"{cw}[{j}]",
                    f"needs {len(outs)} terms ({', '.join(map(str, outs))}), got '{cell}'",
                )
            ante = Connective(
                "and", Proposition(row_var, str(row_term)), Proposition(col_var, col_terms[j])
            )
            cons = tuple(Proposition(str(o), w) for o, w in zip(outs, words))
            rules.append(Rule(ante, cons))
    return rules


def loads(text: str, path="<string>") -> Engine:
    """Build an engine from the text of a fuzzyacc engine file."""
    r = _Reader(path)
    try:
        doc = load_yaml(text, path)
    except BaseFormatError as err:  # the fuzzy layer's own error, for its callers
        raise FormatError(err.path, err.line, err.message) from None
    if doc is None:
        r.fail("file", "is empty")
    doc = r.mapping(doc, "file", _TOP)
    for key in ("inputs", "outputs"):
        if key not in doc:
            r.fail("file", f"missing '{key}'")
    try:
        inputs = {}
        for name, spec in r.mapping(doc["inputs"], "inputs", set(map(str, doc["inputs"]))).items():
            w = f"inputs.{name}"
            spec = r.mapping(spec, w, _INPUT)
            if "range" not in spec or "terms" not in spec:
                r.fail(w, "needs 'range' and 'terms'")
            inputs[str(name)] = InputVariable(
                str(name),
                r.range(spec["range"], f"{w}.range"),
                r.terms(spec["terms"], f"{w}.terms"),
                clamp=bool(spec.get("clamp", True)),
                description=str(spec.get("description", "")),
            )
        outputs = {}
        for name, spec in r.mapping(
            doc["outputs"], "outputs", set(map(str, doc["outputs"]))
        ).items():
            w = f"outputs.{name}"
            spec = r.mapping(spec, w, _OUTPUT)
            if "range" not in spec or "terms" not in spec:
                r.fail(w, "needs 'range' and 'terms'")
            get = lambda k, d, spec=spec: spec.get(k, doc.get(k, d))  # noqa: E731
            weighted = str(get("defuzzifier", "centroid")) in (
                "wtaver",
                "wtsum",
                "WeightedAverage",
                "WeightedSum",
            )
            try:
                outputs[str(name)] = OutputVariable(
                    str(name),
                    r.range(spec["range"], f"{w}.range"),
                    r.terms(spec["terms"], f"{w}.terms"),
                    defuzzifier=str(get("defuzzifier", "centroid")),
                    aggregation=get("aggregation", None if weighted else "max"),
                    resolution=get("resolution", None),
                    default=r.number(get("default", math.nan), f"{w}.default"),
                    lock_range=bool(spec.get("lock_range", False)),
                    lock_previous=bool(spec.get("lock_previous", False)),
                    description=str(spec.get("description", "")),
                )
            except FuzzyError as err:
                r.fail(w, str(err))
        rules = []
        for i, text in enumerate(doc.get("rules") or []):
            try:
                rules.append(parse_rule(str(text)))
            except FuzzyError as err:
                r.fail(f"rules[{i}]", str(err))
        tables = doc.get("tables") or ([doc["table"]] if "table" in doc else [])
        if not isinstance(tables, list):
            r.fail("tables", "must be a list of tables")
        for i, table in enumerate(tables):
            where = "table" if "table" in doc else f"tables[{i}]"
            rules += _table_rules(r, table, where, inputs, outputs)
        if not rules:
            r.fail("file", "has no rules (give 'rules', 'table' or 'tables')")
        block = RuleBlock(
            rules,
            conjunction=doc.get("conjunction", "min"),
            disjunction=doc.get("disjunction", "max"),
            implication=doc.get("implication", "min"),
        )
        return Engine(
            list(inputs.values()),
            list(outputs.values()),
            [block],
            name=str(doc.get("name", Path(str(path)).stem)),
            description=str(doc.get("description", "")),
        )
    except FormatError:
        raise
    except FuzzyError as err:
        raise FormatError(path, None, str(err)) from None


def read(path) -> Engine:
    """Read a fuzzyacc engine file (YAML)."""
    text = read_text(path, FormatError)
    return loads(text, path)


def dumps(engine: Engine) -> str:
    """YAML text of a single-block engine (rules written as a list of texts)."""
    if len(engine.blocks) != 1:
        raise FuzzyError("the YAML engine file holds one rule block; use FLL for several")
    blk = engine.blocks[0]

    def terms(var):
        out = {}
        for n, t in var.terms.items():
            try:
                name, params = mf.to_matlab(t)
            except FuzzyError:
                name, params = t.kind, t.fll_params()
            out[n] = [name, *params]
        return out

    doc = {
        "name": engine.name,
        "description": engine.description,
        "conjunction": blk.conjunction or "none",
        "disjunction": blk.disjunction or "none",
        "implication": blk.implication or "none",
        "inputs": {
            v.name: {"range": list(v.range), "terms": terms(v), "clamp": v.clamp}
            for v in engine.inputs
        },
        "outputs": {
            v.name: {
                "range": list(v.range),
                "terms": terms(v),
                "defuzzifier": v.defuzzifier,
                "aggregation": v.aggregation or "none",
                "resolution": v.resolution,
                "default": "nan" if math.isnan(v.default) else v.default,
                "lock_range": v.lock_range,
                "lock_previous": v.lock_previous,
            }
            for v in engine.outputs
        },
        "rules": [r.text() for r in blk.rules],
    }
    return yaml.safe_dump(doc, sort_keys=False, width=100)

"""Read and write fuzzylite's FuzzyLite Language (FLL).

FLL is line based: ``Engine:``, ``InputVariable:``, ``OutputVariable:`` and ``RuleBlock:``
sections, each followed by indented ``key: value`` lines. What maps onto fuzzyacc:

- ``lock-range`` of an input is :attr:`InputVariable.clamp`; of an output,
  :attr:`OutputVariable.lock_range`.
- ``defuzzifier: Centroid 100`` carries a resolution. By default (``resolution=None``)
  the reader asks for exact defuzzification instead; pass ``resolution="file"`` to keep
  the file's (fuzzylite's default, 1000, where the file names none) or an integer.
- Not supported, and refused with the line named: ``Function`` terms (fuzzyacc never
  evaluates expressions from a file), activation methods other than ``General``,
  Tsukamoto outputs, and output variables used in antecedents.
"""

from __future__ import annotations

import math

from ..atomic import write_text
from ..files import read_text
from .engine import Engine
from .errors import FormatError, FuzzyError
from .terms import Term, make_term
from .variables import InputVariable, OutputVariable, RuleBlock

FUZZYLITE_RESOLUTION = 1000
_DEFUZZ_NAMES = {
    "centroid": "Centroid",
    "bisector": "Bisector",
    "mom": "MeanOfMaximum",
    "som": "SmallestOfMaximum",
    "lom": "LargestOfMaximum",
    "wtaver": "WeightedAverage",
    "wtsum": "WeightedSum",
}
_SECTIONS = ("Engine", "InputVariable", "OutputVariable", "RuleBlock")


def _number(text: str) -> float:
    t = text.strip().lower()
    if t in ("nan", "-nan"):
        return math.nan
    if t in ("inf", "+inf", "infinity"):
        return math.inf
    if t in ("-inf", "-infinity"):
        return -math.inf
    return float(text)


def _bool(text: str) -> bool:
    if text.strip() not in ("true", "false"):
        raise ValueError(f"expected true or false, got '{text.strip()}'")
    return text.strip() == "true"


def _norm(text: str) -> str | None:
    t = text.strip()
    return None if t in ("", "none") else t


class _Section:
    def __init__(self, kind: str, name: str, line: int):
        self.kind = kind
        self.name = name
        self.line = line
        self.items: list[tuple[str, str, int]] = []


def _sections(text: str, path) -> list[_Section]:
    sections: list[_Section] = []
    for no, raw in enumerate(text.splitlines(), start=1):
        line = raw.split("#", 1)[0].rstrip()
        if not line.strip():
            continue
        key, sep, value = line.strip().partition(":")
        if not sep:
            raise FormatError(path, no, f"expected 'key: value', got '{line.strip()}'")
        key = key.strip()
        if key in _SECTIONS:
            sections.append(_Section(key, value.strip(), no))
        elif not sections:
            raise FormatError(path, no, f"'{key}' before any Engine or variable section")
        else:
            sections[-1].items.append((key, value.strip(), no))
    return sections


def _term(value: str, path, no: int) -> tuple[str, Term]:
    parts = value.split()
    if len(parts) < 2:
        raise FormatError(path, no, f"term needs a name and a type, got '{value}'")
    name, kind = parts[0], parts[1]
    if kind == "Function":
        raise FormatError(path, no, f"term '{name}': Function terms are not supported")
    try:
        return name, make_term(kind, [_number(v) for v in parts[2:]])
    except (FuzzyError, ValueError) as err:
        raise FormatError(path, no, f"term '{name}': {err}") from None


def loads(text: str, path="<string>", resolution: int | str | None = None) -> Engine:
    """Build an engine from FLL text. See the module docstring for ``resolution``."""
    sections = _sections(text, path)
    name, description = "engine", ""
    inputs, outputs, blocks = [], [], []
    for sec in sections:
        try:
            if sec.kind == "Engine":
                name = sec.name or name
                description = next((v for k, v, _ in sec.items if k == "description"), "")
            elif sec.kind == "InputVariable":
                inputs.append(_input(sec, path))
            elif sec.kind == "OutputVariable":
                outputs.append(_output(sec, path, resolution))
            else:
                blocks.append(_block(sec, path))
        except FormatError:
            raise
        except (FuzzyError, ValueError) as err:
            raise FormatError(path, sec.line, f"{sec.kind} '{sec.name}': {err}") from None
    try:
        return Engine(inputs, outputs, blocks, name=name, description=description)
    except FuzzyError as err:
        raise FormatError(path, None, str(err)) from None


def read(path, resolution: int | str | None = None) -> Engine:
    """Read an FLL file (see :func:`loads`)."""
    text = read_text(path, FormatError)
    return loads(text, path, resolution)


def _variable_fields(sec: _Section, path):
    fields = {"terms": {}}
    for key, value, no in sec.items:
        try:
            if key == "term":
                tname, term = _term(value, path, no)
                if tname in fields["terms"]:
                    raise FormatError(path, no, f"duplicate term '{tname}'")
                fields["terms"][tname] = term
            elif key == "range":
                lo, hi = (_number(v) for v in value.split())
                fields["range"] = (lo, hi)
            else:
                fields[key] = (value, no)
        except FormatError:
            raise
        except ValueError as err:
            raise FormatError(path, no, f"{key}: {err}") from None
    if "range" not in fields:
        raise FormatError(path, sec.line, f"{sec.kind} '{sec.name}' has no range")
    return fields


def _get(fields, key, convert, default, path):
    if key not in fields:
        return default
    value, no = fields.pop(key)
    try:
        return convert(value)
    except ValueError as err:
        raise FormatError(path, no, f"{key}: {err}") from None


def _input(sec: _Section, path) -> InputVariable:
    f = _variable_fields(sec, path)
    var = InputVariable(
        sec.name,
        f["range"],
        f["terms"],
        clamp=_get(f, "lock-range", _bool, False, path),
        description=_get(f, "description", str, "", path),
        enabled=_get(f, "enabled", _bool, True, path),
    )
    _no_leftovers(f, path)
    return var


def _output(sec: _Section, path, resolution) -> OutputVariable:
    f = _variable_fields(sec, path)
    defuzz_text, defuzz_line = f.pop("defuzzifier", ("Centroid", sec.line))
    parts = defuzz_text.split()
    if not parts or parts[0] == "none":
        raise FormatError(path, defuzz_line, "an output needs a defuzzifier")
    kind, extra = parts[0], parts[1:]
    file_resolution = None
    if extra and extra[0] in ("Tsukamoto",):
        raise FormatError(path, defuzz_line, "Tsukamoto outputs are not supported")
    if extra and extra[0] not in ("TakagiSugeno", "Automatic"):
        try:
            file_resolution = int(extra[0])
        except ValueError:
            raise FormatError(path, defuzz_line, f"bad resolution '{extra[0]}'") from None
    if resolution == "file":
        res = file_resolution or FUZZYLITE_RESOLUTION
    else:
        res = resolution
    weighted = kind in ("WeightedAverage", "WeightedSum")
    var = OutputVariable(
        sec.name,
        f["range"],
        f["terms"],
        defuzzifier=kind,
        aggregation=_get(f, "aggregation", _norm, None, path),
        resolution=None if weighted else res,
        default=_get(f, "default", _number, math.nan, path),
        lock_previous=_get(f, "lock-previous", _bool, False, path),
        lock_range=_get(f, "lock-range", _bool, False, path),
        description=_get(f, "description", str, "", path),
        enabled=_get(f, "enabled", _bool, True, path),
    )
    _no_leftovers(f, path)
    return var


def _no_leftovers(fields, path):
    for key, val in fields.items():
        if key not in ("terms", "range"):
            raise FormatError(path, val[1], f"unknown key '{key}'")


def _block(sec: _Section, path) -> RuleBlock:
    opts = {"conjunction": None, "disjunction": None, "implication": None}
    rules, description, enabled, activation = [], "", True, "General"
    from .rules import parse_rule

    for key, value, no in sec.items:
        try:
            if key == "rule":
                rules.append(parse_rule(value))
            elif key in opts:
                opts[key] = _norm(value)
            elif key == "activation":
                activation = value.split()[0] if value.split() else "General"
            elif key == "enabled":
                enabled = _bool(value)
            elif key == "description":
                description = value
            else:
                raise FormatError(path, no, f"unknown key '{key}'")
        except FormatError:
            raise
        except (FuzzyError, ValueError) as err:
            raise FormatError(path, no, str(err)) from None
    try:
        return RuleBlock(
            rules,
            name=sec.name,
            description=description,
            enabled=enabled,
            activation=activation,
            **opts,
        )
    except FuzzyError as err:
        raise FormatError(path, sec.line, str(err)) from None


# ------------------------------------------------------------------------------ writing
def _fmt(v: float) -> str:
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return repr(float(v))


def _terms(var) -> list[str]:
    return [
        f"  term: {n} {t.kind} {' '.join(_fmt(p) for p in t.fll_params())}"
        for n, t in var.terms.items()
    ]


def dumps(engine: Engine) -> str:
    """FLL text of an engine; :func:`loads` reads it back to an equal engine."""
    b = lambda v: "true" if v else "false"  # noqa: E731
    lines = [f"Engine: {engine.name}"]
    if engine.description:
        lines.append(f"  description: {engine.description}")
    for v in engine.inputs:
        lines += [f"InputVariable: {v.name}"]
        lines += [f"  description: {v.description}"] if v.description else []
        lines += [
            f"  enabled: {b(v.enabled)}",
            f"  range: {_fmt(v.range[0])} {_fmt(v.range[1])}",
            f"  lock-range: {b(v.clamp)}",
            *_terms(v),
        ]
    for v in engine.outputs:
        defuzz = _DEFUZZ_NAMES[v.defuzzifier]
        if v.resolution is not None and not v.is_weighted:
            defuzz += f" {v.resolution}"
        lines += [f"OutputVariable: {v.name}"]
        lines += [f"  description: {v.description}"] if v.description else []
        lines += [
            f"  enabled: {b(v.enabled)}",
            f"  range: {_fmt(v.range[0])} {_fmt(v.range[1])}",
            f"  lock-range: {b(v.lock_range)}",
            f"  aggregation: {v.aggregation or 'none'}",
            f"  defuzzifier: {defuzz}",
            f"  default: {_fmt(v.default)}",
            f"  lock-previous: {b(v.lock_previous)}",
            *_terms(v),
        ]
    for blk in engine.blocks:
        lines += [f"RuleBlock: {blk.name}".rstrip()]
        lines += [f"  description: {blk.description}"] if blk.description else []
        lines += [
            f"  enabled: {b(blk.enabled)}",
            f"  conjunction: {blk.conjunction or 'none'}",
            f"  disjunction: {blk.disjunction or 'none'}",
            f"  implication: {blk.implication or 'none'}",
            f"  activation: {blk.activation}",
            *(f"  rule: {r.text()}" for r in blk.rules),
        ]
    return "\n".join(lines) + "\n"


def write(engine: Engine, path) -> None:
    """Write an engine as an FLL file."""
    write_text(path, dumps(engine))

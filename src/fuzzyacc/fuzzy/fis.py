"""Read MATLAB Fuzzy Logic Toolbox ``.fis`` files (the text format of ``writeFIS``).

Sections ``[System]``, ``[InputN]``, ``[OutputN]`` and ``[Rules]``. A rule line lists one
membership-function index per input, a comma, one per output, the weight in
parentheses and the connective (``: 1`` AND, ``: 2`` OR); 0 leaves a variable out and a
negative index negates it. fuzzylite's extension for hedges (a fraction added to the
index: .01 seldom, .05 somewhat, .2 very, .3 extremely, .99 any) is read too.

Semantics kept from MATLAB: inputs are clipped to their range; Sugeno outputs are the
weighted average (or sum) of each rule's output, whatever ``AggMethod`` says. Mamdani
outputs are defuzzified exactly by default (``resolution=None``); MATLAB itself samples
the output range at 101 points, which this reader does not imitate.
"""

from __future__ import annotations

import math
import re

from ..files import read_text
from . import mf
from .engine import Engine
from .errors import FormatError, FuzzyError
from .rules import Proposition, Rule
from .variables import InputVariable, OutputVariable, RuleBlock

_HEDGE_FRACTIONS = {1: ("seldom",), 5: ("somewhat",), 20: ("very",), 30: ("extremely",)}
_MF_LINE = re.compile(r"^'([^']*)'\s*:\s*'([^']*)'\s*,\s*\[([^\]]*)\]$")
_RULE_LINE = re.compile(r"^([^,]*),([^(]*)\(([^)]*)\)\s*:\s*(\S+)$")


def _norm(name: str, path, line) -> str:
    """MATLAB or fuzzylite snake_case method name -> fuzzylite norm name."""
    simple = {
        "min": "Minimum",
        "prod": "AlgebraicProduct",
        "max": "Maximum",
        "probor": "AlgebraicSum",
        "sum": "UnboundedSum",
    }
    if name in simple:
        return simple[name]
    if re.fullmatch(r"[a-z]+(_[a-z]+)+", name):
        return "".join(w.capitalize() for w in name.split("_"))
    raise FormatError(path, line, f"unsupported method '{name}'")


def _sections(text: str, path):
    sections: list[tuple[str, int, dict]] = []
    for no, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line[0] in "#%":
            continue
        if line.startswith("[") and line.endswith("]"):
            sections.append((line[1:-1], no, {"_lines": []}))
            continue
        if not sections:
            raise FormatError(path, no, "text before the first [Section]")
        name, _, fields = sections[-1]
        if name == "Rules":
            fields["_lines"].append((line, no))
            continue
        key, sep, value = line.partition("=")
        if not sep:
            raise FormatError(path, no, f"expected 'Key=value', got '{line}'")
        key, value = key.strip(), value.strip()
        if key in fields and fields[key][0] != value:
            raise FormatError(path, no, f"{key} given twice with different values")
        if key.startswith("MF"):
            fields.setdefault("_mfs", []).append((key, value, no))
        fields[key] = (value, no)
    return sections


def _str(fields, key, path, sec_line) -> str:
    if key not in fields:
        raise FormatError(path, sec_line, f"missing {key}")
    value, _ = fields[key]
    return value[1:-1] if len(value) >= 2 and value[0] == value[-1] == "'" else value


def _floats(text: str, path, line) -> list[float]:
    try:
        out = [float(v) for v in text.replace(",", " ").split()]
    except ValueError:
        raise FormatError(path, line, f"expected numbers, got '{text}'") from None
    if not all(math.isfinite(x) for x in out):
        raise FormatError(path, line, f"expected finite numbers, got '{text}'")
    return out


def _count(fields, key, path, sec_line) -> int:
    """A field that counts (NumInputs, NumMFs, ...): a whole number, 0 or more."""
    text = _str(fields, key, path, sec_line)
    if not text.strip().isdigit():
        raise FormatError(path, fields[key][1], f"{key}: expected a whole number, got '{text}'")
    return int(text)


def _variable(fields, sec_line, path):
    name = _str(fields, "Name", path, sec_line)
    if "Range" not in fields:
        raise FormatError(path, sec_line, f"variable '{name}': missing Range")
    rng_text, rng_line = fields["Range"]
    rng = _floats(rng_text.strip("[]"), path, rng_line)
    if len(rng) != 2:
        raise FormatError(path, rng_line, f"Range needs two numbers, got {rng_text}")
    terms = {}
    for _key, value, no in fields.get("_mfs", []):
        m = _MF_LINE.match(value)
        if not m:
            raise FormatError(path, no, f"expected 'name':'type',[params], got '{value}'")
        tname, kind, params = m.groups()
        if kind not in mf.MATLAB:
            raise FormatError(path, no, f"unsupported membership function type '{kind}'")
        if tname in terms:
            raise FormatError(path, no, f"duplicate membership function name '{tname}'")
        try:
            terms[tname] = mf.MATLAB[kind](_floats(params, path, no))
        except FuzzyError as err:
            raise FormatError(path, no, str(err)) from None
    n = _count(fields, "NumMFs", path, sec_line) if "NumMFs" in fields else len(terms)
    if n != len(terms):
        raise FormatError(path, sec_line, f"NumMFs={n} but {len(terms)} MF lines")
    return name, tuple(rng), terms


def _index(value: float, names: list[str], what: str, path, line):
    """Rule index with fuzzylite's hedge fraction -> (term name or '', hedges)."""
    hedges: tuple[str, ...] = ()
    whole = int(abs(value))
    frac = round((abs(value) - whole) * 100)
    if frac == 99:
        return "", (("not",) if value < 0 else ()) + ("any",)
    if frac:
        if frac not in _HEDGE_FRACTIONS:
            raise FormatError(path, line, f"rule index {value} has an unknown hedge fraction")
        hedges = _HEDGE_FRACTIONS[frac]
    if value < 0:
        hedges = ("not", *hedges)
    if whole > len(names):
        raise FormatError(path, line, f"rule names {what} {whole} of {len(names)}")
    return names[whole - 1], hedges


def loads(text: str, path="<string>", resolution: int | None = None) -> Engine:
    """Build an engine from .fis text."""
    secs = {name: (no, fields) for name, no, fields in _sections(text, path)}
    if "System" not in secs:
        raise FormatError(path, None, "no [System] section")
    sys_line, system = secs["System"]
    kind = _str(system, "Type", path, sys_line).lower()
    if kind not in ("mamdani", "sugeno"):
        raise FormatError(path, system["Type"][1], f"unsupported Type '{kind}'")
    n_in = _count(system, "NumInputs", path, sys_line)
    n_out = _count(system, "NumOutputs", path, sys_line)
    methods = {}
    for key in ("AndMethod", "OrMethod", "ImpMethod", "AggMethod"):
        if key in system:
            methods[key] = _norm(_str(system, key, path, sys_line), path, system[key][1])
    defuzz = _str(system, "DefuzzMethod", path, sys_line)
    inputs, outputs = [], []
    for i in range(1, n_in + 1):
        if f"Input{i}" not in secs:
            raise FormatError(path, None, f"missing [Input{i}]")
        no, fields = secs[f"Input{i}"]
        name, rng, terms = _variable(fields, no, path)
        inputs.append(InputVariable(name, rng, terms, clamp=True))
    for i in range(1, n_out + 1):
        if f"Output{i}" not in secs:
            raise FormatError(path, None, f"missing [Output{i}]")
        no, fields = secs[f"Output{i}"]
        name, rng, terms = _variable(fields, no, path)
        try:
            outputs.append(
                OutputVariable(
                    name,
                    rng,
                    terms,
                    defuzzifier=defuzz,
                    aggregation=None if kind == "sugeno" else methods.get("AggMethod", "Maximum"),
                    resolution=None if kind == "sugeno" else resolution,
                )
            )
        except FuzzyError as err:
            raise FormatError(path, no, str(err)) from None
    rules = [
        _rule(line, no, inputs, outputs, path)
        for line, no in secs.get("Rules", (0, {"_lines": []}))[1]["_lines"]
    ]
    block = RuleBlock(
        rules,
        conjunction=methods.get("AndMethod", "Minimum"),
        disjunction=methods.get("OrMethod", "Maximum"),
        implication=methods.get("ImpMethod", "Minimum"),
    )
    name = _str(system, "Name", path, sys_line) if "Name" in system else "fis"
    try:
        return Engine(inputs, outputs, [block], name=name)
    except FuzzyError as err:
        raise FormatError(path, None, str(err)) from None


def _rule(line: str, no: int, inputs, outputs, path) -> Rule:
    m = _RULE_LINE.match(line)
    if not m:
        raise FormatError(path, no, f"expected 'in..., out... (weight) : connective', got '{line}'")
    ante, cons, weight, conn = m.groups()
    a = _floats(ante, path, no)
    c = _floats(cons, path, no)
    if len(a) != len(inputs) or len(c) != len(outputs):
        raise FormatError(
            path, no, f"rule needs {len(inputs)} input and {len(outputs)} output indices"
        )
    if conn not in ("1", "2"):
        raise FormatError(path, no, f"connective must be 1 (AND) or 2 (OR), got '{conn}'")
    props = []
    for v, var in zip(a, inputs):
        if v != 0:
            term, hedges = _index(v, list(var.terms), f"MF of '{var.name}'", path, no)
            props.append(Proposition(var.name, term, hedges))
    if not props:
        raise FormatError(path, no, "rule has no antecedent")
    node = props[0]
    from .rules import Connective

    for p in props[1:]:
        node = Connective("and" if conn == "1" else "or", node, p)
    conseq = []
    for v, var in zip(c, outputs):
        if v != 0:
            term, hedges = _index(v, list(var.terms), f"MF of '{var.name}'", path, no)
            conseq.append(Proposition(var.name, term, hedges))
    w = _floats(weight, path, no)
    if len(w) != 1 or not 0 <= w[0] <= 1 or math.isnan(w[0]):
        raise FormatError(path, no, f"weight must be one number in [0, 1], got '{weight}'")
    return Rule(node, tuple(conseq), w[0])


def read(path, resolution: int | None = None) -> Engine:
    """Read a .fis file (see :func:`loads`)."""
    text = read_text(path, FormatError)
    return loads(text, path, resolution)

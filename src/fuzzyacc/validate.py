"""Reading YAML parameter files into validated pydantic models, with one-line errors
that name the file, the field and what is wrong (shared by every layer's files)."""

from __future__ import annotations

import math
import re
import typing
from typing import Annotated

import yaml
from pydantic import AfterValidator, AllowInfNan, BaseModel, ConfigDict, Field, ValidationError
from pydantic import Strict as _StrictType

from .errors import FormatError, did_you_mean

#: the most values a document may hold once its aliases are expanded: a file of a few
#: lines must not expand to billions (the "billion laughs")
MAX_VALUES = 1_000_000
_MERGE = "tag:yaml.org,2002:merge"


class _Loader(yaml.SafeLoader):
    """The safe loader, refusing what it would otherwise read silently: a key given twice
    in one mapping (PyYAML keeps the last) and ``!!binary`` (bytes, which pydantic would
    read as a number)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            if key_node.tag == _MERGE:
                continue  # a merge (<<) may be overridden: that is what it is for
            key = self.construct_object(key_node, deep=True)
            if isinstance(key, typing.Hashable) and key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key!r} given twice", key_node.start_mark
                )
            if isinstance(key, typing.Hashable):
                seen.add(key)
        return super().construct_mapping(node, deep)


def _binary(loader, node):
    raise yaml.constructor.ConstructorError(None, None, "!!binary is not accepted", node.start_mark)


_Loader.add_constructor("tag:yaml.org,2002:binary", _binary)
# YAML 1.2's exponents (1e6, 1.5e3, 2E-3), which YAML 1.1 reads as text without a
# point and a sign (integers still resolve as integers first)
_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9]+)[eE][-+]?[0-9]+$"),
    list("-+.0123456789"),
)


def _check_values(doc, where) -> None:
    """Refuse a document that expands beyond :data:`MAX_VALUES` values or holds a NaN
    (no field of any file means "not a number"); each shared node is counted as often as
    it is referenced, but walked once."""
    sizes: dict[int, int] = {}

    def size(node, path) -> int:
        if isinstance(node, float) and math.isnan(node):
            raise FormatError(where, None, f"{path or 'file'}: NaN is not accepted")
        if not isinstance(node, dict | list):
            return 1
        if id(node) in sizes:
            return sizes[id(node)]
        items = node.items() if isinstance(node, dict) else enumerate(node)
        total = 1
        for key, value in items:
            total += size(value, f"{path}[{key}]" if isinstance(key, int) else
                          (f"{path}.{key}" if path else str(key)))  # fmt: skip
            if total > MAX_VALUES:
                raise FormatError(where, None, f"expands to more than {MAX_VALUES:,} values "
                                  "(aliases): not a parameter file")  # fmt: skip
        sizes[id(node)] = total
        return total

    size(doc, "")


def load_yaml(text: str, where):
    """Parse YAML with the safe loader; errors name the file and the line. A key given
    twice, ``!!binary``, a NaN, nesting deeper than Python recurses and a document that
    expands beyond :data:`MAX_VALUES` values are errors too."""
    try:
        doc = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        problem = getattr(err, "problem", None)
        what = problem if isinstance(err, yaml.constructor.ConstructorError) else "not valid YAML"
        raise FormatError(where, mark.line + 1 if mark else None, what) from None
    except RecursionError:
        raise FormatError(where, None, "nested too deeply") from None
    try:
        _check_values(doc, where)
    except RecursionError:
        raise FormatError(where, None, "nested too deeply") from None
    return doc


def _not_nan(x: float) -> float:
    if math.isnan(x):
        raise ValueError("must be a number, not NaN")
    return x


#: a number as a file gives it: an integer or a decimal (not ``true``, not ``"1"``),
#: finite
Real = Annotated[float, _StrictType(), AllowInfNan(False)]
#: a limit that may be left open: a number or +-``.inf`` (never NaN)
Limit = Annotated[float, _StrictType(), AllowInfNan(True), AfterValidator(_not_nan)]
Positive = Annotated[Real, Field(gt=0)]
NonNegative = Annotated[Real, Field(ge=0)]
Fraction = Annotated[Real, Field(ge=0, le=1)]
PositiveLimit = Annotated[Limit, Field(gt=0)]


#: every file's model: unknown keys refused, numbers finite unless a field says
#: (:data:`Limit`); ``FROZEN``: the same, immutable once read. (Each module declares
#: its own base with one of these, so that linters see a pydantic model.)
STRICT = ConfigDict(extra="forbid", allow_inf_nan=False)
FROZEN = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)


#: how pydantic tags the branch of a union in an error's location: not part of the path
_BRANCH = re.compile(r"^(constrained-|literal\[|function-|union\[|tagged-union\[|chain\[|"
                     r"lax-or-strict|json-or-python|nullable\[|tuple\[|list\[|dict\[)")  # fmt: skip


def field_path(loc) -> str:
    """``vehicles[1].cut_in.gap`` style path of a pydantic error location."""
    out = ""
    for part in loc:
        if isinstance(part, str) and _BRANCH.match(part):
            continue
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out or "file"


def _models(annotation) -> list[type[BaseModel]]:
    """The pydantic models an annotation can hold (through Optional, unions, lists,
    tuples and dicts' values)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    args = typing.get_args(annotation)
    if typing.get_origin(annotation) is typing.Annotated:
        args = args[:1]
    elif typing.get_origin(annotation) is dict:
        args = args[1:]
    return [m for a in args for m in _models(a)]


def fields_at(model: type[BaseModel], loc) -> list[str]:
    """The keys valid at the mapping that error location ``loc`` (its last part the key)
    sits in: the fields of the model there, by their aliases where they have one."""
    models = [model]
    for part in loc[:-1]:
        if not isinstance(part, str) or _BRANCH.match(part):
            continue  # an index or a union's tag: the same models hold
        inner = [f.annotation for m in models if part in m.model_fields
                 for f in [m.model_fields[part]]]  # fmt: skip
        found = [m for a in inner for m in _models(a)]
        models = found or models
    return [f.alias or name for m in models for name, f in m.model_fields.items()]


def _message(model: type[BaseModel], errors: list[dict]) -> str:
    """The one line for a model's validation errors: an unknown key first (with the
    nearest valid key; a misspelt key is also reported missing), else the first error."""
    unknown = [e for e in errors if e["type"] == "extra_forbidden"]
    first = unknown[0] if unknown else errors[0]
    path = field_path(first["loc"])
    if unknown:
        valid = fields_at(model, first["loc"])
        hint = did_you_mean(first["loc"][-1], valid) or f" (valid keys: {', '.join(valid)})"
        return f"{path}: unknown key{hint}"
    msg = first["msg"].removeprefix("Value error, ")
    got = first.get("input")
    shown = first["type"] != "missing"
    extra = f", got {got!r}" if shown and not isinstance(got, dict | list) else ""
    return f"{path}: {msg}{extra}"


def validate(model: type[BaseModel], data, where, what: str = "parameters"):
    """``model`` validated from ``data``; the first problem as a :class:`FormatError`."""
    if not isinstance(data, dict):
        raise FormatError(where, None, f"file: must be a mapping of {what}")
    try:
        return model.model_validate(data)
    except ValidationError as err:
        raise FormatError(where, None, _message(model, err.errors())) from None

"""Reading YAML parameter files into validated pydantic models, with one-line errors
that name the file, the field and what is wrong (shared by every layer's files)."""

from __future__ import annotations

import re
import typing

import yaml
from pydantic import BaseModel, ValidationError

from .errors import FormatError, did_you_mean


def load_yaml(text: str, where):
    """Parse YAML with the safe loader; errors name the file and the line."""
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        raise FormatError(where, mark.line + 1 if mark else None, "not valid YAML") from None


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

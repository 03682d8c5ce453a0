"""Reading YAML parameter files into validated pydantic models, with one-line errors
that name the file, the field and what is wrong (shared by every layer's files)."""

from __future__ import annotations

import re

import yaml
from pydantic import BaseModel, ValidationError

from .errors import FormatError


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


def validate(model: type[BaseModel], data, where, what: str = "parameters"):
    """``model`` validated from ``data``; the first problem as a :class:`FormatError`."""
    if not isinstance(data, dict):
        raise FormatError(where, None, f"file: must be a mapping of {what}")
    try:
        return model.model_validate(data)
    except ValidationError as err:
        first = err.errors()[0]
        msg = first["msg"].removeprefix("Value error, ")
        got = first.get("input")
        shown = first["type"] not in ("missing", "extra_forbidden")
        extra = f", got {got!r}" if shown and not isinstance(got, dict | list) else ""
        raise FormatError(where, None, f"{field_path(first['loc'])}: {msg}{extra}") from None

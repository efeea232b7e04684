"""JSON text, indented by two spaces: the bytes of `json.dumps(data, indent=2,
ensure_ascii=False) + "\\n"`, made faster.

With an indent, the standard library leaves its C encoder for a generator per container, a
second of the CPU time on visitall p06's 900,000 values. Here each container is one loop that
appends to one list, and strings go through the C string encoder; anything else (floats, and
types json would refuse) is handed to json.dumps itself, so nothing reads differently.
"""

from __future__ import annotations

import json
from json.encoder import encode_basestring  # type: ignore[attr-defined]  # the C encoder
from typing import Any


def dumps(data: Any) -> str:
    parts: list[str] = []
    _value(data, "\n", parts)
    parts.append("\n")
    return "".join(parts)


def _value(value: Any, pad: str, parts: list[str]) -> None:
    kind = type(value)
    if kind is str:
        parts.append(encode_basestring(value))
    elif kind is int:
        parts.append(int.__repr__(value))
    elif value is True:
        parts.append("true")
    elif value is False:
        parts.append("false")
    elif value is None:
        parts.append("null")
    elif isinstance(value, dict):
        if not value:
            parts.append("{}")
            return
        inner = pad + "  "
        opening = "{" + inner
        for key, item in value.items():
            if not isinstance(key, str):
                key = json.dumps(key)  # a number, true, false or null key: json's spelling
            parts.append(opening + encode_basestring(key) + ": ")
            _value(item, inner, parts)
            opening = "," + inner
        parts.append(pad + "}")
    elif isinstance(value, list | tuple):
        if not value:
            parts.append("[]")
            return
        inner = pad + "  "
        opening = "[" + inner
        for item in value:
            parts.append(opening)
            _value(item, inner, parts)
            opening = "," + inner
        parts.append(pad + "]")
    else:
        parts.append(json.dumps(value, ensure_ascii=False))

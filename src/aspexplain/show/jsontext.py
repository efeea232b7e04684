"""JSON text, indented by two spaces: the bytes of `json.dumps(data, indent=2,
ensure_ascii=False) + "\\n"`, made faster.

With an indent, the standard library leaves its C encoder for a generator per container, a
second of the CPU time on visitall p06's 900,000 values. Here each container is one loop that
appends to one list, and strings go through the C string encoder; anything else (floats, and
types json would refuse) is handed to json.dumps itself, so nothing reads differently.

An iterator (a generator) is written as an array whose items are made as they are reached;
`write` hands the text on in pieces as it goes, so a long array of links made one at a time
is never held whole, neither as values nor as text (`explain --format json` of 2,000 toggles:
330 MB of text, 2 million links).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterator
from json.encoder import encode_basestring  # the C encoder
from typing import Any

_SPILL = 8192  # pieces of text held before `write` hands them on: some 100 kB


class _Parts(list[str]):
    """The pieces of text made so far; `spill` hands them to `out`, if there is one, once
    there are many (checked between the items of an iterator, where long arrays are)."""

    def __init__(self, out: Callable[[str], None] | None = None) -> None:
        super().__init__()
        self.out = out

    def spill(self) -> None:
        if self.out is not None and len(self) >= _SPILL:
            self.out("".join(self))
            self.clear()


def dumps(data: Any) -> str:
    parts = _Parts()
    _value(data, "\n", parts)
    parts.append("\n")
    return "".join(parts)


def write(data: Any, out: Callable[[str], None]) -> None:
    """Write the text of `dumps(data)` to `out`, in pieces, as it is made: `out` gets the
    same text in total, but never all of it at once."""
    parts = _Parts(out)
    _value(data, "\n", parts)
    parts.append("\n")
    out("".join(parts))


def _value(value: Any, pad: str, parts: _Parts) -> None:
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
    elif isinstance(value, list | tuple | Iterator):
        # an iterator is written as a list, each item handed on (spilled) once written
        spill = isinstance(value, Iterator)
        inner = pad + "  "
        opening = "[" + inner
        for item in value:
            parts.append(opening)
            _value(item, inner, parts)
            opening = "," + inner
            if spill:
                parts.spill()
        parts.append("[]" if opening[0] == "[" else pad + "]")
    else:
        parts.append(json.dumps(value, ensure_ascii=False))

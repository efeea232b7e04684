"""Where an entry of a TOML file stands, for the lexicon's messages: tomllib keeps no places.

locate() finds the line and column of a key (or of one character of its value) from the
file's text; it is read only when a message needs it.
"""

from __future__ import annotations

import re

from aspexplain.errors import Location

_KEY = r"""(?:[A-Za-z0-9_-]+|"(?:[^"\\\n]|\\.)*"|'[^'\n]*')"""
_DOTTED = rf"{_KEY}(?:[ \t]*\.[ \t]*{_KEY})*"
_HEADER = re.compile(rf"[ \t]*\[\[?[ \t]*({_DOTTED})[ \t]*\]")
_ASSIGN = re.compile(rf"[ \t]*({_DOTTED})[ \t]*=")


def _key_path(dotted: str) -> tuple[str, ...]:
    """`a."b c".d` -> ('a', 'b c', 'd'), with TOML's own quoting and escapes."""
    import tomllib  # here, not at the top: explaining without a lexicon file never reads TOML

    try:
        table: object = tomllib.loads(f"{dotted} = 0")
    except tomllib.TOMLDecodeError:
        return ()
    path = []
    while isinstance(table, dict) and len(table) == 1:
        ((key, table),) = table.items()
        path.append(key)
    return tuple(path)


def locate(text: str, file: str, path: tuple[str, ...], phrase: str | None = None,
            index: int = 0) -> Location:
    """Where the entry at `path` (section, key, ..) stands, for messages: tomllib keeps no
    positions. The first header or key line naming all of `path`, or something inside it (a
    dotted header `[a.b]` for an unknown section `a`), wins, else the one naming the most of it
    (an inline table's line for its `true` key). Lines inside multi-line strings can mislead
    this, which costs only the position. Given a `phrase`, the place is that of its character
    at `index`, in the first value after the entry's place that reads as the phrase.

    Lines are split at newlines only, as TOML does: `str.splitlines` also splits at U+2028 and
    other characters a comment or string may hold, which would shift every later line.
    """
    table: tuple[str, ...] = ()
    best, best_depth = (0, 0, 0), 0
    offset = 0
    for number, line in enumerate(text.split("\n"), start=1):
        line_start, offset = offset, offset + len(line) + 1
        header = _HEADER.match(line)
        if header:
            table = found = _key_path(header.group(1))
            column = line.index("[") + 1
        else:
            assign = _ASSIGN.match(line)
            if assign is None:
                continue
            found = table + _key_path(assign.group(1))
            column = assign.start(1) + 1
        if found[: len(path)] == path:
            best = (number, column, line_start + column - 1)
            break
        if best_depth < len(found) < len(path) and path[: len(found)] == found:
            best, best_depth = (number, column, line_start + column - 1), len(found)
    number, column, start = best
    if phrase is not None and number:
        place = _phrase_place(text, start, phrase, index)
        if place is not None:
            number, column = place
    return Location(file, number, column)


# What a basic string's one-character escapes stand for.
_ESCAPES = {"b": "\b", "t": "\t", "n": "\n", "f": "\f", "r": "\r", '"': '"', "\\": "\\"}


def _literal(text: str, start: int) -> tuple[int, str, list[int]]:
    """The TOML string literal at `start` of `text` (any of its four kinds): where it ends, its
    value, and for each character of the value the offset in `text` it was written at (that of
    its backslash for an escape). The file has been read by tomllib, so it is well formed."""
    quote = text[start]
    multi = text.startswith(quote * 3, start)
    basic = quote == '"'
    position = start + (3 if multi else 1)
    if multi:  # a newline right after the opening quotes is not part of the value
        position += 2 if text.startswith("\r\n", position) else text.startswith("\n", position)
    chars: list[str] = []
    offsets: list[int] = []
    while position < len(text):
        char = text[position]
        if multi and text.startswith(quote * 3, position):
            run = 3
            while run < 5 and text.startswith(quote, position + run):
                run += 1
            chars += quote * (run - 3)  # up to two quotes before the closing three are value
            offsets += range(position, position + run - 3)
            return position + run, "".join(chars), offsets
        if not multi and char in (quote, "\n"):
            return position + 1, "".join(chars), offsets
        if basic and char == "\\":
            escape = text[position + 1: position + 2]
            if escape in _ESCAPES:
                chars.append(_ESCAPES[escape])
                offsets.append(position)
                position += 2
            elif escape in ("u", "U"):
                digits = 4 if escape == "u" else 8
                chars.append(chr(int(text[position + 2: position + 2 + digits], 16)))
                offsets.append(position)
                position += 2 + digits
            else:  # a line-ending backslash: it and all the white space after it are dropped
                position += 1
                while position < len(text) and text[position] in " \t\r\n":
                    position += 1
            continue
        if multi and text.startswith("\r\n", position):
            chars.append("\n")  # tomllib reads a CRLF in a multi-line string as one newline
            offsets.append(position)
            position += 2
            continue
        chars.append(char)
        offsets.append(position)
        position += 1
    return position, "".join(chars), offsets


def _phrase_place(text: str, start: int, phrase: str, index: int) -> tuple[int, int] | None:
    """Line and column of character `index` of `phrase`, in the first string value at or after
    offset `start` of `text` whose value is `phrase` (strings followed by `=` or `.` are keys).
    None if there is none: a position that is not sure is not given."""
    position = start
    try:
        while position < len(text):
            char = text[position]
            if char == "#":  # a comment, where a quote starts no string
                end = text.find("\n", position)
                position = len(text) if end < 0 else end
                continue
            if char not in "\"'":
                position += 1
                continue
            position, value, offsets = _literal(text, position)
            if value == phrase and text[position:].lstrip(" \t")[:1] not in ("=", "."):
                offset = offsets[index]
                return (text.count("\n", 0, offset) + 1,
                        offset - (text.rfind("\n", 0, offset) + 1) + 1)
    except (ValueError, IndexError):  # not as tomllib read it; no position rather than a wrong one
        return None
    return None

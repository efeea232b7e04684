"""A small s-expression reader for PDDL and plan files, with line and column for every node.

Why our own reader: the PyPI PDDL parsers we tried reject files the IPC corpus contains
(`pddl` 0.5.1 fails on upper-case `(:INIT` and on `object` declared as a type; others lack
positions for error messages). PDDL's surface syntax is only parentheses, names and `;` comments,
so a reader of our own is short, and it can report `file:line:col` for everything it returns.
The reader is iterative, so deeply nested input cannot exhaust Python's stack.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from aspexplain.errors import Location, PDDLSyntaxError


@dataclass(frozen=True)
class Token:
    """A name (anything between parentheses, whitespace and comments) and where it stands."""

    text: str
    location: Location

    @property
    def lower(self) -> str:
        return self.text.lower()


@dataclass(frozen=True)
class SList:
    """A parenthesised list and the location of its opening parenthesis."""

    items: tuple[SExpr, ...]
    location: Location

    def head(self) -> str:
        """The lower-cased first name, or '' when the list is empty or starts with a list."""
        if self.items and isinstance(self.items[0], Token):
            return self.items[0].lower
        return ""


SExpr = Token | SList

# A line ends at \r\n, \r (old Mac files) or \n, and nowhere else: a comment stops there, and
# line numbers count exactly these, as editors do (str.splitlines would also break at \f, \x85..).
LINE_BREAK = re.compile(r"\r\n|\r|\n")
_TOKEN = re.compile(r"\s+|;[^\r\n]*|\(|\)|[^\s();]+")


def parse(text: str, file: str) -> list[SExpr]:
    """Read every top-level expression in `text`."""
    stack: list[tuple[list[SExpr], Location]] = []
    top: list[SExpr] = []
    line, line_start = 1, 0
    for match in _TOKEN.finditer(text):
        piece = match.group()
        start = match.start()
        if piece[0].isspace():
            if "\n" in piece or "\r" in piece:
                line += piece.count("\n") + piece.count("\r") - piece.count("\r\n")
                line_start = start + max(piece.rfind("\n"), piece.rfind("\r")) + 1
            continue
        if piece[0] == ";":
            continue
        location = Location(file, line, start - line_start + 1)
        if piece == "(":
            stack.append(([], location))
        elif piece == ")":
            if not stack:
                raise PDDLSyntaxError("unexpected ')' with no matching '('", location)
            items, opened = stack.pop()
            node = SList(tuple(items), opened)
            (stack[-1][0] if stack else top).append(node)
        else:
            (stack[-1][0] if stack else top).append(Token(piece, location))
    if stack:
        raise PDDLSyntaxError("'(' is never closed", stack[-1][1])
    return top

"""A small s-expression reader for PDDL and plan files, with line and column for every node.

Why our own reader: the PyPI PDDL parsers we tried reject files the IPC corpus contains
(`pddl` 0.5.1 fails on upper-case `(:INIT` and on `object` declared as a type; others lack
positions for error messages). PDDL's surface syntax is only parentheses, names and `;` comments,
so a reader of our own is short, and it can report `file:line:col` for everything it returns.
The reader is iterative, so deeply nested input cannot exhaust Python's stack.

Speed and memory: a 50 MB problem holds millions of names, and nearly all of them are never
shown in a message. So a node keeps only its offset in the text, and its line and column are
counted when its `location` is asked for (`errors.Location.at`). A list that holds only names
and lists of names, such as a whole `(:init (at a) (at b) ...)` without comments, is read by one
regular expression and kept as a span of the text: its items are made when first asked for, and
`flat_items` hands out the lists of names inside it as plain strings, without a node per name.
"""

from __future__ import annotations

import re
from bisect import bisect_right
from collections.abc import Iterator

from aspexplain.errors import Location, PDDLSyntaxError

# A line ends at \r\n, \r (old Mac files) or \n, and nowhere else: a comment stops there, and
# line numbers count exactly these, as editors do (str.splitlines would also break at \f, \x85..).
LINE_BREAK = re.compile(r"\r\n|\r|\n")
# The next node after any whitespace and comments: a list of at most two levels without comments
# (group 1; possessive, so a failed attempt stops at the first third level or ';' and costs no
# backtracking), else a lone '(' or ')', else a name. At the end, only what is skipped matches.
_NEXT = re.compile(
    r"(?:\s++|;[^\r\n]*+)*+(?:(\((?:[^();]++|\([^();]*+\))*+\))|([()])|([^\s();]++))?"
)
_NAME = re.compile(r"[^\s();]+")
_FLAT = re.compile(r"\(([^();]*+)\)|([^\s();]+)")


class Source:
    """The text of one file, to turn offsets into line and column when a message needs one.

    Lines are counted from the nearest place counted before (kept in order), so reporting
    places in file order costs one pass over the text however many there are."""

    __slots__ = ("_counted", "_offsets", "file", "text")

    def __init__(self, text: str, file: str) -> None:
        self.text = text
        self.file = file
        # the places counted so far, ascending, and the line and line start of each
        self._offsets = [0]
        self._counted = [(1, 0)]

    def location(self, offset: int) -> Location:
        return Location.at(self.file, self, offset)

    def node_at(self, offset: int) -> SList:
        """The list of names only (as `flat_items` gives it) that opens at `offset`."""
        return SList(None, self, offset, self.text.index(")", offset) + 1)

    def name_location(self, offset: int, index: int) -> Location:
        """Where the name `index` of the list of names only at `offset` stands."""
        names = _NAME.finditer(self.text, offset + 1)
        for _ in range(index):
            next(names)
        return self.location(next(names).start())

    def line_column(self, offset: int) -> tuple[int, int]:
        """The 1-based line and column of `offset` (never between a \r and its \n)."""
        text = self.text
        nearest = bisect_right(self._offsets, offset) - 1
        start = self._offsets[nearest]
        line, line_start = self._counted[nearest]
        breaks = (text.count("\n", start, offset) + text.count("\r", start, offset)
                  - text.count("\r\n", start, offset))
        if breaks:
            line += breaks
            line_start = max(text.rfind("\n", start, offset), text.rfind("\r", start, offset)) + 1
        if nearest == len(self._offsets) - 1:
            self._offsets.append(offset)
            self._counted.append((line, line_start))
        return line, offset - line_start + 1


class Token:
    """A name (anything between parentheses, whitespace and comments) and where it stands."""

    __slots__ = ("_offset", "_where", "text")

    def __init__(self, text: str, location: Location | Source, offset: int = -1) -> None:
        self.text = text
        self._where = location  # a Location, or the Source that `offset` is in
        self._offset = offset

    @property
    def location(self) -> Location:
        where = self._where
        return where.location(self._offset) if isinstance(where, Source) else where

    @property
    def lower(self) -> str:
        return self.text.lower()

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Token):
            return NotImplemented
        return (self.text, self.location) == (other.text, other.location)

    def __hash__(self) -> int:
        return hash((self.text, self.location))

    def __repr__(self) -> str:
        return f"Token(text={self.text!r}, location={self.location!r})"


class SList:
    """A parenthesised list and the location of its opening parenthesis.

    A list read as a span (see the module's docstring) makes its items when first asked for."""

    __slots__ = ("_end", "_items", "_offset", "_where")

    def __init__(self, items: tuple[SExpr, ...] | None, location: Location | Source,
                 offset: int = -1, end: int = -1) -> None:
        self._items = items  # None: a span from offset to end of the Source's text
        self._where = location
        self._offset = offset
        self._end = end

    @property
    def items(self) -> tuple[SExpr, ...]:
        if self._items is None:
            assert isinstance(self._where, Source)
            self._items = tuple(_span_items(self._where, self._offset + 1, self._end - 1))
        return self._items

    @property
    def location(self) -> Location:
        where = self._where
        return where.location(self._offset) if isinstance(where, Source) else where

    def head(self) -> str:
        """The lower-cased first name, or '' when the list is empty or starts with a list."""
        if self._items is None:
            assert isinstance(self._where, Source)
            first = _NEXT.match(self._where.text, self._offset + 1, self._end - 1)
            return first.group(3).lower() if first and first.group(3) else ""
        if self._items and isinstance(self._items[0], Token):
            return self._items[0].lower
        return ""

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, SList):
            return NotImplemented
        return (self.items, self.location) == (other.items, other.location)

    def __hash__(self) -> int:
        return hash((self.items, self.location))

    def __repr__(self) -> str:
        return f"SList(items={self.items!r}, location={self.location!r})"


SExpr = Token | SList


def flat_items(node: SList, first: int = 0) -> Iterator[tuple[list[str], int] | SExpr]:
    """The items of `node` from index `first` on, a list of names only as a pair: its names as
    written, and its offset in `source_of(node)` (see `Source.node_at`). For the readers of
    long sections such as :init, which would otherwise make a node per name."""
    where = node._where
    if node._items is not None:
        for item in node._items[first:]:
            if isinstance(item, SList) and item._items is None and isinstance(item._where, Source):
                inner = item._where.text[item._offset + 1:item._end - 1]
                if "(" not in inner:
                    yield inner.split(), item._offset
                    continue
            yield item
        return
    assert isinstance(where, Source)
    matches = _FLAT.finditer(where.text, node._offset + 1, node._end - 1)
    for _ in range(first):
        next(matches, None)
    for match in matches:
        inner = match.group(1)
        if inner is None:
            yield Token(match.group(2), where, match.start())
        else:
            yield inner.split(), match.start()


def source_of(node: SList) -> Source | None:
    """The Source a node was read from (None for one made by hand)."""
    return node._where if isinstance(node._where, Source) else None


def _span_items(source: Source, start: int, end: int) -> Iterator[SExpr]:
    """The items of a list read as a span: names, and lists of names (themselves spans)."""
    for match in _FLAT.finditer(source.text, start, end):
        if match.lastindex == 1:
            yield SList(None, source, match.start(), match.end())
        else:
            yield Token(match.group(2), source, match.start())


def _read(source: Source, start: int, end: int) -> list[SExpr]:
    """The nodes between `start` and `end` of the text."""
    text = source.text
    stack: list[tuple[list[SExpr], int]] = []
    items: list[SExpr] = []
    next_node = _NEXT.match
    position = start
    while position < end:
        match = next_node(text, position, end)
        assert match is not None  # _NEXT matches anywhere: whitespace and comments at least
        position = match.end()
        if match.lastindex is None:
            continue  # whitespace and comments up to the end
        if match.lastindex == 1:
            items.append(SList(None, source, match.start(1), position))
        elif match.lastindex == 3:
            items.append(Token(match.group(3), source, match.start(3)))
        elif match.group(2) == "(":
            stack.append((items, match.start(2)))
            items = []
        else:
            if not stack:
                raise PDDLSyntaxError("unexpected ')' with no matching '('",
                                      source.location(match.start(2)))
            outer, opened = stack.pop()
            outer.append(SList(tuple(items), source, opened))
            items = outer
    if stack:
        raise PDDLSyntaxError("'(' is never closed", source.location(stack[-1][1]))
    return items


def parse(text: str, file: str) -> list[SExpr]:
    """Read every top-level expression in `text`."""
    return _read(Source(text, file), 0, len(text))

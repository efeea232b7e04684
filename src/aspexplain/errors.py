"""The exceptions aspexplain raises, each carrying the exit code the CLI turns it into.

Every error the user can cause is an `AspexplainError`; the CLI prints `str(error)` as one line and
exits with `error.exit_code`. Anything else escaping is a bug of ours.
"""

from __future__ import annotations

import math

# the exit codes were defined here first: keep them importable from here
from aspexplain.exitcodes import EXIT_BAD_INPUT as EXIT_BAD_INPUT
from aspexplain.exitcodes import EXIT_INVALID_PLAN as EXIT_INVALID_PLAN
from aspexplain.exitcodes import EXIT_OK as EXIT_OK
from aspexplain.exitcodes import EXIT_TIMEOUT as EXIT_TIMEOUT

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    from typing import Protocol

    class _Lines(Protocol):
        """What turns an offset into line and column (sexpr.Source)."""

        def line_column(self, offset: int) -> tuple[int, int]: ...


# A message shows a name as given, but a name may be a megabyte long (an action, a file): each
# run of non-space characters is cut to SHOWN_MAX, and the whole line to LINE_MAX, so that every
# line said stays one short line (`brief`).
SHOWN_MAX = 100
LINE_MAX = 500


def cut(text: str, limit: int = SHOWN_MAX) -> str:
    """`text` whole when it has at most `limit` characters, else its start and its end around
    '…', `limit` characters in all: the start says which name it is, the end keeps a closing
    quote or parenthesis and a file's own name."""
    if len(text) <= limit:
        return text
    tail = limit // 4
    return text[: limit - tail - 1] + "\N{HORIZONTAL ELLIPSIS}" + text[len(text) - tail:]


def brief(line: str) -> str:
    """`line` with every run of more than SHOWN_MAX non-space characters (a name, a token, a
    path) cut, and then the whole line cut to LINE_MAX: what every message goes through."""
    if len(line) <= SHOWN_MAX:
        return line
    import re  # here: most runs never say anything, and re costs start-up time

    line = re.sub(rf"\S{{{SHOWN_MAX + 1},}}", lambda run: cut(run.group()), line)
    return cut(line, LINE_MAX)


class Location:
    """A place in an input file: 1-based line and column; 0 means unknown.

    A reader may give an offset into the text instead (`Location.at`): the line and column are
    then counted when first asked for, since most places are never shown. Compared, hashed and
    printed by file, line and column either way. (Not a dataclass: millions of these are made
    for a large problem, and a class with slots is half the size.)"""

    __slots__ = ("_column", "_line", "_source", "file")

    def __init__(self, file: str, line: int = 0, column: int = 0) -> None:
        self.file = file
        self._line = line
        self._column = column
        self._source: _Lines | None = None

    @classmethod
    def at(cls, file: str, source: _Lines, offset: int) -> Location:
        """The place at `offset` of `source`'s text, counted only when asked for."""
        location = cls.__new__(cls)
        location.file = file
        location._line = 0
        location._column = offset
        location._source = source
        return location

    def _count(self) -> None:
        if self._source is not None:
            self._line, self._column = self._source.line_column(self._column)
            self._source = None

    @property
    def line(self) -> int:
        self._count()
        return self._line

    @property
    def column(self) -> int:
        self._count()
        return self._column

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Location):
            return NotImplemented
        return (self.file, self.line, self.column) == (other.file, other.line, other.column)

    def __hash__(self) -> int:
        return hash((self.file, self.line, self.column))

    def __repr__(self) -> str:
        return f"Location(file={self.file!r}, line={self.line!r}, column={self.column!r})"

    def __str__(self) -> str:
        line, column = self.line, self.column
        if line and column:
            return f"{self.file}:{line}:{column}"
        if line:
            return f"{self.file}:{line}"
        return self.file


class AspexplainError(Exception):
    """Base class: a problem with the user's input, reported as one line."""

    exit_code = EXIT_BAD_INPUT

    def __init__(self, message: str, location: Location | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.location = location

    def __str__(self) -> str:
        if self.location is None:
            return brief(self.message)
        return brief(f"{self.location}: {self.message}")


class InputError(AspexplainError):
    """A file cannot be read: missing, a directory, not text."""


class PDDLSyntaxError(AspexplainError):
    """The text is not well-formed PDDL (parentheses, section keywords, shapes)."""


class PDDLSemanticError(AspexplainError):
    """Well-formed PDDL that refers to something undefined, or has the wrong arity or type."""


class UnsupportedError(AspexplainError):
    """A PDDL feature beyond STRIPS with negation, typing, constants and equality."""


class PlanError(AspexplainError):
    """A plan file that cannot be read, or a step that does not fit the domain."""


class InvalidPlanError(AspexplainError):
    """A plan that is not applicable, or does not reach the goal."""

    exit_code = EXIT_INVALID_PLAN


class UsageError(AspexplainError):
    """An argument that cannot mean anything, such as a time limit that is not above 0."""


class TimeLimitError(AspexplainError):
    """`--timeout` (or `timeout=`) was reached before anything was decided: while reading,
    grounding the plan's steps, checking the plan or preparing the search. There is nothing
    to show then, so the run ends with this one line; past that point the output holds what
    was decided instead (Explanation.complete is False)."""

    exit_code = EXIT_TIMEOUT


def positive_limit(value: object, name: str, unit: str, hint: str = "") -> float:
    """`value` as a float when it is a finite number above 0, else a one-line `UsageError`.

    A limit of nan would compare false with everything and so silently mean "no limit"; 0, a
    negative or an infinite one means nothing useful either (to have no limit, give none).
    """
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise UsageError(f"{name}={value!r}: give a number of {unit} above 0{hint}")
    try:
        number = float(value)
    except OverflowError:  # an int beyond float's range
        number = math.inf
    if not (math.isfinite(number) and number > 0):
        raise UsageError(f"{name}={value!r}: give a finite number of {unit} above 0{hint}")
    return number

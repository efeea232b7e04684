"""The exceptions aspexplain raises, each carrying the exit code the CLI turns it into.

Every error the user can cause is an `AspexplainError`; the CLI prints `str(error)` as one line and
exits with `error.exit_code`. Anything else escaping is a bug of ours.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

# the exit codes were defined here first: keep them importable from here
from aspexplain.exitcodes import EXIT_BAD_INPUT as EXIT_BAD_INPUT
from aspexplain.exitcodes import EXIT_INVALID_PLAN as EXIT_INVALID_PLAN
from aspexplain.exitcodes import EXIT_OK as EXIT_OK
from aspexplain.exitcodes import EXIT_TIMEOUT as EXIT_TIMEOUT


@dataclass(frozen=True)
class Location:
    """A place in an input file: 1-based line and column; 0 means unknown."""

    file: str
    line: int = 0
    column: int = 0

    def __str__(self) -> str:
        if self.line and self.column:
            return f"{self.file}:{self.line}:{self.column}"
        if self.line:
            return f"{self.file}:{self.line}"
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
            return self.message
        return f"{self.location}: {self.message}"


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

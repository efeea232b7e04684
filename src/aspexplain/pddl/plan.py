"""Read sequential plans: IPC plan files and the compact `(a x);(b y)` form.

IPC files (Fast Downward, LAMA, VAL's input) hold one `(action arg ...)` per line, with `;`
comments, blank lines, optional `N:` step prefixes and `[duration]` suffixes, in any case.
"""

from __future__ import annotations

import re
from typing import NamedTuple

from aspexplain.errors import Location, PlanError
from aspexplain.pddl.sexpr import LINE_BREAK

_STEP = re.compile(
    r"^(?P<prefix>\s*(?:(?P<time>\d+(?:\.\d*)?|\.\d+)\s*:)?\s*)\((?P<body>[^()]*)\)\s*"
    r"(?:\[(?P<duration>[^\[\]]*)\])?\s*$"
)


class PlanStep(NamedTuple):
    """A step as written: action name and arguments, with where it stands."""

    action: str
    args: tuple[str, ...]
    location: Location
    # a temporal plan's `TIME:` and `[DURATION]`, as written (design-temporal.md 1); a
    # sequential plan's are ignored
    time: str | None = None
    duration: str | None = None


def _step(text: str, location: Location) -> PlanStep:
    match = _STEP.match(text)
    if match is None:
        raise PlanError(f"expected a step such as (action arg ...), found '{text.strip()}'",
                        location)
    names = match.group("body").split()
    if not names:
        raise PlanError("empty step '()': expected (action arg ...)", location)
    column = location.column + len(match.group("prefix"))
    return PlanStep(names[0], tuple(names[1:]), Location(location.file, location.line, column),
                    match.group("time"), match.group("duration"))


def parse_plan_file(text: str, file: str) -> list[PlanStep]:
    """Read an IPC plan file; lines end where the PDDL reader's do, so line numbers agree."""
    steps: list[PlanStep] = []
    for number, line in enumerate(LINE_BREAK.split(text), start=1):
        content = line.split(";", 1)[0]
        if content.strip():
            steps.append(_step(content, Location(file, number, 1)))
    return steps


def parse_compact(text: str, file: str = "<plan>") -> list[PlanStep]:
    """Read the command-line form `(a x);(b y)` (an empty string is the empty plan)."""
    steps: list[PlanStep] = []
    column = 1
    for piece in text.split(";"):
        if piece.strip():
            offset = len(piece) - len(piece.lstrip())
            steps.append(_step(piece.strip(), Location(file, 1, column + offset)))
        column += len(piece) + 1
    return steps


"""Read the user's inputs, given as paths, as text or on standard input, into a ground `Task`.

Reading files is where most bad input shows up first: a missing file, a directory, a binary
or non-UTF-8 file. Each becomes one `InputError` line naming the file.

Which of path and text a `str` is: a name that exists is a file, whatever it holds (`plan (1).txt`
is a common name); otherwise a string that spans lines or starts as text does (with '(', a ';'
comment or a plan's `N:`) is the text itself; anything else is a file that is not there, so a
mistyped `p (2)/domain.pddl` says "no such file". A `Path` is always a file.
"""

from __future__ import annotations

import errno
import gc
import os
import re
import stat
from pathlib import Path
from typing import BinaryIO, NamedTuple

from aspexplain.deadline import Deadline, Phase, no_phase
from aspexplain.errors import AspexplainError, InputError, Location
from aspexplain.pddl.domain import Domain, Problem, parse_domain, parse_problem
from aspexplain.pddl.limits import DEFAULT_MAX_INPUT_MB as DEFAULT_MAX_INPUT_MB
from aspexplain.pddl.plan import PlanStep, parse_compact, parse_plan_file
from aspexplain.task.grounding import ground
from aspexplain.task.model import Task

Source = str | Path

# the names a FOLDER's plan may have: ours, and what Fast Downward writes (`sas_plan`, or
# `sas_plan.1`, `sas_plan.2`, ... in anytime mode)
PLAN_NAMES = ("plan", "plan.txt", "plan.ipc", "sas_plan")
_NUMBERED_PLAN = re.compile(r"sas_plan\.\d+")
# how text starts, as opposed to a file name: a '(', a ';' comment, or a plan's `N:` prefix
_TEXT_START = re.compile(r"\s*(?:[(;]|\d+(?:\.\d*)?\s*:)")
STDIN_NAME = "<stdin>"
# how much text read counts as one unit of work between two looks at the deadline
_BYTES_PER_POLL_UNIT = 64


class Text(NamedTuple):
    """An input's text and the name errors should use for it."""

    text: str
    name: str


def _decode(data: bytes, name: str) -> Text:
    if b"\0" in data:
        raise InputError("is a binary file, expected text", Location(name))
    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        before = data[: error.start]
        line = before.count(b"\n") + 1
        column = error.start - (before.rfind(b"\n") + 1) + 1
        raise InputError("is not UTF-8 text", Location(name, line, column)) from None
    return Text(text, name)


def _missing(path: Path) -> InputError:
    """Why `path` cannot be opened although it may be named in its folder: say what it is."""
    name = str(path)
    if path.is_symlink():
        try:
            path.stat()
        except OSError as error:
            if error.errno == errno.ELOOP:
                return InputError("is a symbolic link loop (the links point at each other), "
                                  "not a file", Location(name))
        return InputError(f"is a symbolic link to '{os.readlink(path)}', which does not exist",
                          Location(name))
    return InputError("no such file", Location(name))


def _over(name: str, max_mb: float, error: type[AspexplainError]) -> AspexplainError:
    return error(f"is over the input limit of {max_mb:g} MB (--max-input-mb raises it)",
                 Location(name))


def read_bounded(stream: BinaryIO, max_mb: float, name: str,
                 error: type[AspexplainError] = InputError, size: int = 0) -> bytes:
    """At most `max_mb` of `stream`'s bytes, refused with one `error` line as soon as there are
    more: a pipe, a FIFO or a device such as /dev/zero has no size up front and may never end.
    `size` is what the stream is expected to hold (a regular file's), read in one go."""
    limit = int(max_mb * 2**20)
    chunks: list[bytes] = []
    total = 0
    want = max(size + 1, 2**20)  # a regular file's whole text at once: one buffer, no join
    while total <= limit and (chunk := stream.read(min(want, limit + 1 - total))):
        chunks.append(chunk)
        total += len(chunk)
    if total > limit:
        raise _over(name, max_mb, error)
    return chunks[0] if len(chunks) == 1 else b"".join(chunks)


def read_limited(path: Path, max_mb: float, error: type[AspexplainError] = InputError) -> bytes:
    """The bytes of the file at `path`, kept to the input limit: a regular file over it is
    refused by its size, unread; anything else (a FIFO, /dev/zero, a link to one) is read only
    up to the limit. An `OSError` (missing, a directory, no permission) is the caller's to say."""
    with path.open("rb") as file:
        info = os.fstat(file.fileno())
        size = info.st_size if stat.S_ISREG(info.st_mode) else 0
        if size > max_mb * 2**20:
            raise error(f"is {size / 2**20:.1f} MB, over the input limit of {max_mb:g} MB "
                        "(--max-input-mb raises it)", Location(str(path)))
        return read_bounded(file, max_mb, str(path), error, size)


def read_file(path: Path, max_mb: float = DEFAULT_MAX_INPUT_MB) -> Text:
    name = str(path)
    if "\0" in name:  # only from Python callers: no command-line argument holds one
        raise InputError("names no file: the name holds a NUL character", Location(repr(name)))
    try:
        if not path.exists():
            raise _missing(path)
        if path.is_dir():
            raise InputError("is a directory, expected a file", Location(name))
        data = read_limited(path, max_mb)
    except OSError as error:
        raise _unreadable(error, name) from None
    return _decode(data, name)


def _unreadable(error: OSError, name: str) -> InputError:
    """An input that the system refuses to open, as one line: a name too long to be a file's
    (the system's error would echo the whole name), no permission, ..."""
    if error.errno == errno.ENAMETOOLONG:
        return InputError(f"names no file: the name is too long ({len(name):,} characters)",
                          Location(name))
    return InputError(f"cannot be read: {error.strerror or error}", Location(name))


def read_stream(stream: BinaryIO, max_mb: float = DEFAULT_MAX_INPUT_MB,
                name: str = STDIN_NAME) -> Text:
    """Standard input (`-` on the command line), bounded like a file. It has no size up front,
    so it is read in chunks, and refused as soon as it holds more than the limit."""
    try:
        data = read_bounded(stream, max_mb, name)
    except OSError as error:
        raise InputError(f"cannot be read: {error.strerror}", Location(name)) from None
    return _decode(data, name)


def _names_a_file(source: str) -> bool:
    """Whether a `str` source is a path (see the module's docstring), not the text itself."""
    if source and os.path.lexists(source):
        return True  # a dangling link or a loop too: read_file says what it is
    return not ("\n" in source.strip() or _TEXT_START.match(source))


def read_pddl(source: Source | Text, kind: str, max_mb: float) -> Text:
    """A domain or problem: a path, text already read, or PDDL text itself."""
    if isinstance(source, Text):
        return source
    if isinstance(source, str) and not _names_a_file(source):
        return Text(source, f"<{kind}>")
    if not str(source):
        raise InputError("no such file", Location("''"))
    return read_file(Path(source), max_mb)


class Loaded(NamedTuple):
    """A parsed, grounded input, with the warnings reading it produced."""

    domain: Domain
    problem: Problem
    task: Task
    plan_name: str
    warnings: tuple[str, ...]
    max_mb: float = DEFAULT_MAX_INPUT_MB  # the input limit they were read with: the lexicon's too


def _plan_steps(plan: Source | Text, max_mb: float) -> tuple[list[PlanStep], str]:
    if isinstance(plan, str) and not plan.strip():
        return [], "<plan>"  # the empty plan
    if isinstance(plan, str) and not _names_a_file(plan):
        # plan text: one step per line as in a plan file, or the compact "(a x);(b y)"
        if "\n" in plan.strip():
            return parse_plan_file(plan, "<plan>"), "<plan>"
        return parse_compact(plan), "<plan>"
    text = plan if isinstance(plan, Text) else read_file(Path(plan), max_mb)
    return parse_plan_file(text.text, text.name), text.name


def load(
    domain: Source | Text,
    problem: Source | Text,
    plan: Source | Text,
    max_mb: float = DEFAULT_MAX_INPUT_MB,
    deadline: Deadline | None = None,
    phase: Phase = no_phase,
) -> Loaded:
    """Parse domain, problem and plan, and ground the plan's steps.

    A `Path` is a file. A `str` is a file when it names one that exists; else it is the text
    itself when it spans lines or starts with '(' (or ';', or a plan's `N:`; for the plan, a
    blank string is the empty plan too); else it is a file that is missing. A `Text` was read
    already (standard input). Grounding the steps stops at `deadline` (a TimeLimitError).
    `phase` names the two parts, "reading" and "grounding", to the progress line.
    """
    # Reading makes millions of objects for a large problem and no reference cycles, so the
    # cycle collector, which would walk them all again each time a generation fills, is off
    # meanwhile (a third of the time on a 50 MB problem); reference counting still frees.
    collecting = gc.isenabled()
    gc.disable()
    try:
        deadline = deadline or Deadline(None)
        with phase("reading"):
            domain_text = read_pddl(domain, "domain", max_mb)
            problem_text = read_pddl(problem, "problem", max_mb)
            parsed_domain, domain_warnings = parse_domain(domain_text.text, domain_text.name)
            deadline.poll(len(domain_text.text) // _BYTES_PER_POLL_UNIT,
                          lambda: f"reading {domain_text.name}")
            parsed_problem, problem_warnings = parse_problem(
                problem_text.text, problem_text.name, parsed_domain, deadline)
            steps, plan_name = _plan_steps(plan, max_mb)
            deadline.poll(len(steps), lambda: f"reading {plan_name}")
        with phase("grounding"):
            task = ground(parsed_domain, parsed_problem, steps, deadline)
    finally:
        if collecting:
            gc.enable()
    warnings = tuple(domain_warnings + problem_warnings)
    return Loaded(parsed_domain, parsed_problem, task, plan_name, warnings, max_mb)


def folder_triple(folder: Path) -> tuple[Path, Path, Path]:
    """domain.pddl, the one problem and the plan inside an example folder."""
    try:
        return _folder_triple(folder)
    except OSError as error:  # a name too long, a folder that cannot be listed
        raise _unreadable(error, str(error.filename or folder)) from None


def folder_pair(folder: Path, give: str = "DOMAIN PROBLEM") -> tuple[Path, Path]:
    """domain.pddl and the one problem inside a folder; `give` is what the command takes
    instead of the folder, for the messages."""
    try:
        return _folder_pair(folder, give)
    except OSError as error:
        raise _unreadable(error, str(error.filename or folder)) from None


def _folder_pair(folder: Path, give: str) -> tuple[Path, Path]:
    if not folder.is_dir():
        raise InputError(f"is not a folder; give {give} or a FOLDER", Location(str(folder)))
    domain = folder / "domain.pddl"
    if not domain.is_file():
        raise InputError("holds no domain.pddl", Location(str(folder)))
    problem = folder / "problem.pddl"
    if not problem.is_file():
        others = sorted(p.name for p in folder.glob("*.pddl") if p.name != "domain.pddl")
        if len(others) != 1:
            found = ", ".join(others) if others else "none"
            raise InputError(
                f"needs one problem file besides domain.pddl (found: {found}); "
                f"give {give} instead",
                Location(str(folder)),
            )
        problem = folder / others[0]
    return domain, problem


def _folder_triple(folder: Path) -> tuple[Path, Path, Path]:
    domain, problem = _folder_pair(folder, "DOMAIN PROBLEM PLAN")
    plans = [folder / name for name in PLAN_NAMES if (folder / name).is_file()]
    plans += sorted(p for p in folder.glob("sas_plan.*")
                    if _NUMBERED_PLAN.fullmatch(p.name) and p.is_file())
    plans += sorted(p for p in folder.glob("*.plan") if p.is_file())
    if len(plans) != 1:
        found = ": " + ", ".join(p.name for p in plans) if plans else ""
        raise InputError(
            f"needs exactly one plan file ({', '.join(PLAN_NAMES)}, sas_plan.N or *.plan), "
            f"found {len(plans)}{found}; give DOMAIN PROBLEM PLAN instead",
            Location(str(folder)),
        )
    return domain, problem, plans[0]

"""Read the user's inputs, given as paths or as text, into a ground `Task`.

Reading files is where most bad input shows up first: a missing file, a directory, a binary
or non-UTF-8 file. Each becomes one `InputError` line naming the file.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from aspexplain.errors import InputError, Location
from aspexplain.grounding import ground
from aspexplain.pddl import Domain, Problem, parse_domain, parse_problem
from aspexplain.plan import parse_compact, parse_plan_file
from aspexplain.task import Task

Source = str | Path

PLAN_NAMES = ("plan", "plan.txt", "plan.ipc")
# Reading costs about 2 s and 70 MB of memory per MB of PDDL; real domains and problems are far
# smaller (the largest IPC corpus problem has 159 KB), so larger files are refused up front.
DEFAULT_MAX_INPUT_MB = 20


@dataclass(frozen=True)
class Text:
    """An input's text and the name errors should use for it."""

    text: str
    name: str


def read_file(path: Path, max_mb: float = DEFAULT_MAX_INPUT_MB) -> Text:
    name = str(path)
    if not path.exists():
        raise InputError("no such file", Location(name))
    if path.is_dir():
        raise InputError("is a directory, expected a file", Location(name))
    try:
        size = path.stat().st_size
        if size > max_mb * 2**20:
            raise InputError(f"is {size / 2**20:.1f} MB, over the input limit of {max_mb:g} MB "
                             "(--max-input-mb raises it)", Location(name))
        data = path.read_bytes()
    except OSError as error:
        raise InputError(f"cannot be read: {error.strerror}", Location(name)) from None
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


def read_pddl(source: Source, kind: str, max_mb: float) -> Text:
    """A domain or problem: a path, or PDDL text itself (anything holding a parenthesis)."""
    if isinstance(source, str) and "(" in source:
        return Text(source, f"<{kind}>")
    return read_file(Path(source), max_mb)


@dataclass(frozen=True)
class Loaded:
    """A parsed, grounded input, with the warnings reading it produced."""

    domain: Domain
    problem: Problem
    task: Task
    plan_name: str
    warnings: tuple[str, ...]


def load(
    domain: Source, problem: Source, plan: Source, max_mb: float = DEFAULT_MAX_INPUT_MB
) -> Loaded:
    """Parse domain, problem and plan, and ground the plan's steps.

    A `str` holding a parenthesis is the text itself (for the plan, so is a blank string: the
    empty plan); anything else is a path.
    """
    domain_text = read_pddl(domain, "domain", max_mb)
    problem_text = read_pddl(problem, "problem", max_mb)
    parsed_domain, domain_warnings = parse_domain(domain_text.text, domain_text.name)
    parsed_problem, problem_warnings = parse_problem(problem_text.text, problem_text.name,
                                                     parsed_domain)
    if isinstance(plan, str) and ("(" in plan or not plan.strip()):
        # plan text: one step per line as in a plan file, or the compact "(a x);(b y)"
        steps = parse_plan_file(plan, "<plan>") if "\n" in plan.strip() else parse_compact(plan)
        plan_name = "<plan>"
    else:
        plan_text = read_file(Path(plan), max_mb)
        steps = parse_plan_file(plan_text.text, plan_text.name)
        plan_name = plan_text.name
    task = ground(parsed_domain, parsed_problem, steps)
    warnings = tuple(domain_warnings + problem_warnings)
    return Loaded(parsed_domain, parsed_problem, task, plan_name, warnings)


def folder_triple(folder: Path) -> tuple[Path, Path, Path]:
    """domain.pddl, the one problem and the plan inside an example folder."""
    if not folder.is_dir():
        raise InputError("is not a folder; give DOMAIN PROBLEM PLAN or a FOLDER",
                         Location(str(folder)))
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
                "give DOMAIN PROBLEM PLAN instead",
                Location(str(folder)),
            )
        problem = folder / others[0]
    plans = [folder / name for name in PLAN_NAMES if (folder / name).is_file()]
    plans += sorted(folder.glob("*.plan"))
    if len(plans) != 1:
        raise InputError(
            f"needs exactly one plan file ({', '.join(PLAN_NAMES)} or *.plan), "
            f"found {len(plans)}",
            Location(str(folder)),
        )
    return domain, problem, plans[0]

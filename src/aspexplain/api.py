"""The Python API: explain a plan, validate a plan, write a plan's ASP instance."""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Callable
from pathlib import Path
from typing import Literal

from aspexplain.deadline import SECONDS_PER_DEMANDER, Deadline, grounding_estimate
from aspexplain.decide.decided import Decisions
from aspexplain.decide.demanders import decide_all
from aspexplain.errors import positive_limit
from aspexplain.explanation import (
    GOAL,
    INIT,
    CausalLink,
    Consumer,
    Demander,
    Explanation,
    LinkGroup,
    Producer,
    StepSpan,
)
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.solve.windows import INIT_PRODUCER, Windows
from aspexplain.task.model import Fact, Task
from aspexplain.task.sources import Loaded, Source, load
from aspexplain.task.validate import validate
from aspexplain.words.lexicon import LEXICON_NAME, Lexicon, load_lexicon
from aspexplain.words.verbalize import causal_explanations, explanations


def _producer(raw: int) -> Producer:
    return INIT if raw == INIT_PRODUCER else raw


def _consumer(raw: int, task: Task) -> Consumer:
    return GOAL if raw == len(task.steps) else raw


def _link_groups(task: Task, windows: Windows, decided: Decisions) -> list[LinkGroup]:
    """The windows as groups of producers: the steps of a window are one slice of the
    fact's achievers, shared, so a fact re-produced n times for n consumers stays linear."""
    achievers: dict[Fact, list[int]] = {}
    for step in task.steps:
        for fact in task.made(step.index):
            achievers.setdefault(fact, []).append(step.index)
    shared = {fact: tuple(steps) for fact, steps in achievers.items()}
    groups = []
    tables: tuple[tuple[Literal["E", "D"], dict[tuple[Fact, int], int | None]], ...] = (
        ("E", windows.e), ("D", windows.d))
    for kind, table in tables:
        for (fact, consumer), last_false in table.items():
            if kind == "E" and ((fact, consumer) in decided.undecided
                                or consumer in decided.unexamined_steps):
                continue  # not known to be an enabler rather than a demander
            steps = shared.get(fact, ())
            start = 0 if last_false is None else bisect_right(steps, last_false)
            span = StepSpan(steps, start, bisect_left(steps, consumer, lo=start))
            groups.append(LinkGroup(kind, str(fact), _consumer(consumer, task),
                                    (fact, consumer) in windows.from_init, span))
    return groups


def explain_task(
    task: Task,
    shortcuts: bool = True,
    lexicon: Lexicon | None = None,
    timeout: float | None = None,
    progress: Callable[[int, int], None] = lambda done, total: None,
    causal_only: bool = False,
    causal_words: bool = True,
    decisions: Decisions | None = None,
    deadline: Deadline | None = None,
) -> Explanation:
    """Explain a ground task whose plan is valid (see `validate`), worded by `lexicon`.

    `shortcuts=False` turns off every sound shortcut: the ASP search decides every question.
    With `timeout` (seconds), questions not decided in time are listed as undecided.
    `causal_only` computes the causal links alone (the standard approach), no demanders.
    `causal_words=False` leaves `causal_explanations` empty: the causal links are still
    computed, but not worded (a command that does not show the wording saves that time).
    `decisions`, if given, is filled with what was decided and how (`Decisions.paths`).
    `deadline` is the `timeout` started earlier (by `explain` and the command line, before
    reading); when it passes before the search starts, a TimeLimitError says so.
    """
    deadline = deadline or Deadline(timeout)
    instance = instance_facts(task, deadline)
    decided = Decisions() if decisions is None else decisions
    fixed = 2 * grounding_estimate(instance)

    def room() -> float:
        # the links and words come after the search and must be done: leave room for them,
        # for the instance (twice the links' grounding) and for each demander found so far,
        # but never more than most of the limit
        return min(fixed + SECONDS_PER_DEMANDER * len(decided.demanders),
                   0.8 * (deadline.seconds or 0))

    if not causal_only:
        decide_all(task, instance, shortcuts, deadline.reserving(room), progress, decided)
    windows = solver.link_windows(task, instance, decided.demanders)
    groups = [] if causal_only else _link_groups(task, windows, decided)
    causal = [
        CausalLink(_producer(raw.producer), str(raw.fact), _consumer(raw.consumer, task))
        for raw in windows.causal
    ]
    demanders = [Demander(str(fact), step) for fact, step in decided.demanders]
    undecided = [Demander(str(fact), step) for fact, step in decided.undecided]
    computed = Explanation(
        plan=tuple(str(step) for step in task.steps),
        link_groups=tuple(sorted(groups, key=LinkGroup.sort_key)),
        causal_links=tuple(sorted(causal, key=CausalLink.sort_key)),
        demanders=tuple(sorted(demanders, key=Demander.sort_key)),
        superfluous_steps=tuple(sorted(decided.superfluous_steps)),
        undecided=tuple(sorted(undecided, key=Demander.sort_key)),
        undecided_steps=tuple(sorted(decided.undecided_steps)),
        unexamined_steps=tuple(sorted(decided.unexamined_steps)),
        causal_only=causal_only,
    )
    words = lexicon or Lexicon()
    return computed._replace(
        explanations=tuple(explanations(computed, task, words)),
        causal_explanations=tuple(causal_explanations(computed, task, words)) if causal_words
        else (),
    )


def find_lexicon(loaded: Loaded, lexicon: Source | None = None) -> Lexicon:
    """The lexicon given, else `lexicon.toml` beside the domain file, else the default wording;
    read under the input limit the inputs were read with."""
    if lexicon is None:
        beside = Path(loaded.domain.file).parent / LEXICON_NAME
        if loaded.domain.file.startswith("<") or not beside.is_file():
            return Lexicon()
        lexicon = beside
    objects = {**loaded.domain.constants, **loaded.problem.objects}
    return load_lexicon(Path(lexicon), loaded.domain,
                        {key: entry.name.text for key, entry in objects.items()}, loaded.max_mb)


def _time_limit(timeout: float | None) -> float | None:
    """None, or a finite number of seconds above 0: nan would silently mean "no limit"."""
    return None if timeout is None else positive_limit(timeout, "timeout", "seconds",
                                                      " (None: no limit)")


def explain(
    domain: Source,
    problem: Source,
    plan: Source,
    *,
    lexicon: Source | None = None,
    shortcuts: bool = True,
    timeout: float | None = None,
) -> Explanation:
    """Explain `plan` for `problem` in `domain`; each is a path or the text itself.

    A `pathlib.Path` is a file. A `str` is a file when one of that name exists; else it is the
    text itself when it spans lines or starts with '(' (a plan: one step per line, or
    `(a x);(b y)`; a blank plan is the empty plan); else it is a missing file. The wording
    comes from `lexicon` (a TOML file), else from `lexicon.toml` beside the domain file.
    With `timeout` (seconds, a finite number above 0; None: no limit), what is not decided in
    time is listed in `undecided`; the time counts from the call, and when it is over before
    anything is decided (a large task still grounding), `TimeLimitError` is raised. Raises an
    `AspexplainError` subclass, whose `str()` is one line, for a bad argument, unreadable
    input or an invalid plan.
    """
    limit = _time_limit(timeout)  # before reading anything, as the command line does
    deadline = Deadline(limit)
    loaded = load(domain, problem, plan, deadline=deadline)
    validate(loaded.task, loaded.plan_name)
    return explain_task(loaded.task, shortcuts, find_lexicon(loaded, lexicon), limit,
                        deadline=deadline)


def validate_plan(domain: Source, problem: Source, plan: Source) -> int:
    """The number of steps of a valid plan (0 for the empty plan, which is valid when the goal
    holds initially); an invalid one raises `InvalidPlanError` naming the first failing step
    or the unmet goal facts. Inputs are read as by `explain`."""
    loaded = load(domain, problem, plan)
    validate(loaded.task, loaded.plan_name)
    return len(loaded.task.steps)


def facts(domain: Source, problem: Source, plan: Source) -> str:
    """The ASP instance of a valid plan, as `aspexplain facts` prints it."""
    loaded = load(domain, problem, plan)
    validate(loaded.task, loaded.plan_name)
    return instance_facts(loaded.task)

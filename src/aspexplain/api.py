"""The Python API: explain a plan, validate a plan, write a plan's ASP instance."""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Literal

from aspexplain.deadline import (
    SECONDS_PER_DEMANDER,
    Deadline,
    Phase,
    grounding_estimate,
    no_phase,
)
from aspexplain.decide.decided import Decisions
from aspexplain.decide.parallel import decide_jobs, decide_on_cluster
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
    Scheduled,
    StepSpan,
)
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.solve.plan_uses import temporal_support_facts
from aspexplain.solve.windows import INIT_PRODUCER, Windows
from aspexplain.task.model import Fact, Task
from aspexplain.task.sources import Loaded, Source, load
from aspexplain.task.validate import validate
from aspexplain.words.lexicon import LEXICON_NAME, Lexicon, load_lexicon
from aspexplain.words.paragraphs import step_causal_explanations, step_explanations

if TYPE_CHECKING:  # planning and whynot's words are imported by the calls that use them:
    # an explain of a small plan starts without them (issue 24's start-up figure); so are
    # decimal and the timeline, for temporal plans
    from decimal import Decimal

    from aspexplain.planning.planner import Planned
    from aspexplain.words.whynot import WhyNot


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
                                    (fact, consumer) in windows.from_init, span,
                                    static=task.static(fact)))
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
    jobs: int = 1,
    scheduler: str | None = None,
    phase: Phase = no_phase,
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
    `jobs` worker processes decide the demanders of a large plan (decide/parallel.py); the
    explanation is the same for every number of them. `scheduler` (a Dask scheduler's
    address, `tcp://HOST:8786`; the dask extra) sends those shares to a cluster's workers
    instead, `jobs` of them (1, the default: one a thread of the cluster).
    `phase(name)` is entered around each long part ("deciding", "links", "words"): the
    command line's progress line (show/progress.py) names it.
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
        with phase("deciding"):
            if scheduler is not None:
                decide_on_cluster(task, instance, scheduler, jobs if jobs > 1 else None,
                                  shortcuts, deadline.reserving(room), progress, decided)
            else:
                decide_jobs(task, instance, jobs, shortcuts, deadline.reserving(room), progress,
                            decided)
    if task.temporal:
        with phase("links and words"):
            return _temporal_explanation(task, instance, decided, causal_only,
                                         lexicon or Lexicon(), causal_words)
    with phase("links"):
        windows = solver.link_windows(task, instance, decided.demanders)
        groups = [] if causal_only else _link_groups(task, windows, decided)
        causal = [
            CausalLink(_producer(raw.producer), str(raw.fact), _consumer(raw.consumer, task))
            for raw in windows.causal
        ]
    computed = _assembled(task, decided, groups, causal, causal_only)
    with phase("words"):
        return _worded(computed, task, lexicon or Lexicon(), causal_words)


def _assembled(task: Task, decided: Decisions, groups: list[LinkGroup],
               causal: list[CausalLink], causal_only: bool,
               schedule: tuple[Scheduled, ...] = ()) -> Explanation:
    """The explanation of the decisions and the links found, each part sorted, not worded
    yet: the same for every semantics (a temporal plan adds its schedule)."""
    demanders = [Demander(str(fact), step) for fact, step in decided.demanders]
    undecided = [Demander(str(fact), step) for fact, step in decided.undecided]
    return Explanation(
        plan=tuple(str(step) for step in task.steps),
        link_groups=tuple(sorted(groups, key=LinkGroup.sort_key)),
        causal_links=tuple(sorted(causal, key=CausalLink.sort_key)),
        demanders=tuple(sorted(demanders, key=Demander.sort_key)),
        superfluous_steps=tuple(sorted(decided.superfluous_steps)),
        undecided=tuple(sorted(undecided, key=Demander.sort_key)),
        undecided_steps=tuple(sorted(decided.undecided_steps)),
        unexamined_steps=tuple(sorted(decided.unexamined_steps)),
        causal_only=causal_only,
        schedule=schedule,
    )


def _worded(computed: Explanation, task: Task, words: Lexicon,
            causal_words: bool) -> Explanation:
    """`computed` with its paragraphs (and, with `causal_words`, the causal ones)."""
    return computed._replace(
        explanations=tuple(step_explanations(computed, task, words)),
        causal_explanations=(tuple(step_causal_explanations(computed, task, words))
                             if causal_words else ()),
    )


_CONSUMER_SNAPS: dict[str, str | None] = {"start": "start", "end": "end", "all": "over all",
                                          "at": None}


def _temporal_explanation(task: Task, instance: str, decided: Decisions, causal_only: bool,
                          words: Lexicon, causal_words: bool) -> Explanation:
    """explain_task for a temporal plan: the links of asp/temporal_links.lp between snaps, as
    groups of one fact and one consumer snap, and the schedule (design-temporal.md 4, 6)."""
    from decimal import Decimal

    from aspexplain.task.timeline import Timeline, shown_time

    timeline = Timeline(task)
    raw = solver.temporal_links(task, instance, () if causal_only else decided.demanders,
                                temporal_support_facts(task))
    static = {str(Fact(atom, positive)) for atom in task.atoms
              if atom not in task.changed_atoms for positive in (True, False)}
    grouped: dict[tuple[str, str, Consumer, str | None], list[tuple[int, str | None]]] = {}
    inits: set[tuple[str, str, Consumer, str | None]] = set()
    causal = []
    for link in raw:
        producer: Producer = INIT
        producer_snap = None
        if link.producer is not None:
            happening = timeline.happenings[link.producer]
            producer = happening.step
            producer_snap = None if happening.snap == "at" else happening.snap
        consumer: Consumer = GOAL
        consumer_snap = None
        if link.consumer is not None:
            consumer = link.consumer[0]
            consumer_snap = _CONSUMER_SNAPS[link.consumer[1]]
        if link.kind == "causal":
            causal.append(CausalLink(producer, str(link.fact), consumer, producer_snap,
                                     consumer_snap))
            continue
        if causal_only:
            continue
        if (link.kind == "E" and consumer != GOAL and consumer_snap in (None, "start")
                and ((link.fact, consumer) in decided.undecided
                     or consumer in decided.unexamined_steps)):
            continue  # not known to be an enabler rather than a demander
        key = (link.kind, str(link.fact), consumer, consumer_snap)
        if producer == INIT:
            inits.add(key)
            grouped.setdefault(key, [])
        else:
            grouped.setdefault(key, []).append((int(producer), producer_snap))
    groups = []
    for key, producers in grouped.items():
        kind, fact, consumer, consumer_snap = key
        producers.sort(key=lambda p: (timeline.start_at[p[0]] if p[1] != "end"
                                      else timeline.end_at[p[0]]))
        groups.append(LinkGroup("E" if kind == "E" else "D", fact, consumer, key in inits,
                                tuple(p[0] for p in producers), consumer_snap,
                                tuple(p[1] for p in producers), fact in static))
    schedule = tuple(Scheduled(step.index, shown_time(step.time or Decimal(0)),
                               shown_time(step.finish or Decimal(0))) for step in task.steps)
    return _worded(_assembled(task, decided, groups, causal, causal_only, schedule), task, words,
                   causal_words)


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


def _epsilon(epsilon: float | str | Decimal | None) -> Decimal:
    """How far apart interfering snaps must be: a finite number of 0 or more, read exactly
    (a float by its shortest repr: 0.001 is 0.001)."""
    from decimal import Decimal

    from aspexplain.errors import UsageError
    from aspexplain.task.timeline import EPSILON

    if epsilon is None:
        return EPSILON
    try:
        value = Decimal(repr(epsilon) if isinstance(epsilon, float) else str(epsilon))
    except ArithmeticError:
        raise UsageError(f"epsilon: {epsilon!r} is not a number") from None
    if not value.is_finite() or value < 0:
        raise UsageError(f"epsilon: {epsilon!r} is not a finite number of 0 or more")
    return value


def _sequential_epsilon(task: Task, epsilon: object) -> None:
    """`epsilon` for a sequential plan, refused rather than ignored (as the command line)."""
    from aspexplain.errors import UsageError

    if epsilon is not None and not task.temporal:
        raise UsageError("epsilon: the plan is sequential (no durative actions), so it has no "
                         "snaps to keep apart")


def _time_limit(timeout: float | None) -> float | None:
    """None, or a finite number of seconds above 0: nan would silently mean "no limit"."""
    return None if timeout is None else positive_limit(timeout, "timeout", "seconds",
                                                      " (None: no limit)")


def explain(
    domain: Source,
    problem: Source,
    plan: Source | None = None,
    *,
    lexicon: Source | None = None,
    shortcuts: bool = True,
    timeout: float | None = None,
    epsilon: float | str | Decimal | None = None,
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
    input or an invalid plan. Without `plan`, a shortest plan is found first (`plan`) and
    explained; no plan: an `InvalidPlanError`. A temporal plan (durative actions, `TIME: (a x)
    [DURATION]` lines: docs/temporal.md) is checked with interfering snaps at least `epsilon`
    apart (default 0.001; 0: only snaps at the same time); the result has its `schedule`, and
    its links name their snaps. A temporal domain is not planned for: give its plan.
    """
    limit = _time_limit(timeout)  # before reading anything, as the command line does
    separation = _epsilon(epsilon)
    deadline = Deadline(limit)
    loaded = load(domain, problem, "" if plan is None else plan, deadline=deadline)
    if plan is None:
        loaded, _ = planned_loaded(loaded, deadline=deadline)
    _sequential_epsilon(loaded.task, epsilon)
    validate(loaded.task, loaded.plan_name, separation)
    return explain_task(loaded.task, shortcuts, find_lexicon(loaded, lexicon), limit,
                        deadline=deadline)


def validate_plan(domain: Source, problem: Source, plan: Source, *,
                  epsilon: float | str | Decimal | None = None) -> int:
    """The number of steps of a valid plan (0 for the empty plan, which is valid when the goal
    holds initially); an invalid one raises `InvalidPlanError` naming the first failing step
    or the unmet goal facts. Inputs are read as by `explain`, and `epsilon` is its."""
    separation = _epsilon(epsilon)
    loaded = load(domain, problem, plan)
    _sequential_epsilon(loaded.task, epsilon)
    validate(loaded.task, loaded.plan_name, separation)
    return len(loaded.task.steps)


def facts(domain: Source, problem: Source, plan: Source) -> str:
    """The ASP instance of a valid plan, as `aspexplain facts` prints it."""
    loaded = load(domain, problem, plan)
    validate(loaded.task, loaded.plan_name)
    return instance_facts(loaded.task)


def planned_loaded(loaded: Loaded, max_steps: int | None = None,
                   deadline: Deadline | None = None) -> tuple[Loaded, Planned]:
    """`loaded` (read with the empty plan) with a shortest plan in its place, found by the
    ASP planner (planning/planner.py) and validated; its plan name is "<planned>". No plan: an
    InvalidPlanError saying why (exit 1); the deadline passed first: a TimeLimitError."""
    from aspexplain.errors import InvalidPlanError, Location, TimeLimitError
    from aspexplain.planning.planner import DEFAULT_MAX_STEPS, TIMEOUT, plan_problem
    from aspexplain.planning.reachable import GIVE_A_PLAN, refuse_temporal

    refuse_temporal(loaded.domain, GIVE_A_PLAN)
    planned, task = plan_problem(loaded.domain, loaded.problem,
                                 DEFAULT_MAX_STEPS if max_steps is None else max_steps,
                                 deadline)
    if task is None or planned.status == TIMEOUT:
        if planned.status == TIMEOUT:
            raise TimeLimitError(f"the time limit was reached while planning, before a plan of "
                                 f"at most {planned.max_steps} steps was found")
        raise InvalidPlanError(planned.why_none(), Location(loaded.problem.file))
    return loaded._replace(task=task, plan_name="<planned>"), planned


def plan(domain: Source, problem: Source, *, max_steps: int | None = None,
         timeout: float | None = None) -> Planned:
    """A shortest plan for `problem` in `domain` (each a path or the text, as for `explain`),
    with `:action-costs` and `(:metric minimize (total-cost))` the cheapest, found by the ASP
    planner over at most `max_steps` steps (default 100) and validated. The result's `status`
    says whether it was found (then it has the fewest steps, or is the cheapest: `cost`),
    proved not to exist within the bound, found but not proven the cheapest ("not proven
    optimal": actions that cost 0), or cut by `timeout` (seconds; with costs, `steps` are then
    the best plan found so far, if any)."""
    from aspexplain.planning.planner import DEFAULT_MAX_STEPS, plan_problem

    limit = _time_limit(timeout)
    deadline = Deadline(limit)
    loaded = load(domain, problem, "", deadline=deadline)
    planned, _ = plan_problem(loaded.domain, loaded.problem,
                              DEFAULT_MAX_STEPS if max_steps is None else _steps(max_steps),
                              deadline)
    return planned


def _steps(max_steps: int) -> int:
    from aspexplain.errors import UsageError

    if isinstance(max_steps, bool) or not isinstance(max_steps, int) or max_steps < 0:
        raise UsageError(f"max_steps={max_steps!r}: expected a number of steps, 0 or more")
    return max_steps


def whynot_loaded(loaded: Loaded, lexicon: Lexicon, step: int | None = None, *,
                  instead: str | None = None, without: str | None = None,
                  skip: bool = False, max_steps: int | None = None,
                  deadline: Deadline | None = None) -> WhyNot:
    """The contrastive answer (planning/contrast.py) for a loaded, valid plan: with `instead`,
    "why not B instead of step `step`?"; with `without`, "why not without B?"; with `skip`,
    "why not without step `step`?"."""
    from aspexplain.planning import contrast
    from aspexplain.planning.planner import DEFAULT_MAX_STEPS
    from aspexplain.planning.reachable import WHYNOT_SEQUENTIAL, refuse_temporal
    from aspexplain.words.why import answer, demander_witnesses
    from aspexplain.words.whynot import WhyNot, verdict_text

    refuse_temporal(loaded.domain, WHYNOT_SEQUENTIAL)
    bound = DEFAULT_MAX_STEPS if max_steps is None else _steps(max_steps)
    task = loaded.task
    b_answer = None
    if instead is not None and step is not None:
        found, contrast_task = contrast.instead(loaded.domain, loaded.problem, task, step,
                                                instead, bound, deadline)
        action = contrast.ground_action(loaded.domain, loaded.problem, instead, "--instead")
        if contrast_task is not None:
            explanation = explain_task(contrast_task, lexicon=lexicon)
            witnesses = demander_witnesses(contrast_task, explanation, step=step)
            b_answer = answer(explanation, contrast_task, lexicon, step, witnesses)
    elif without is not None:
        found, _ = contrast.without(loaded.domain, loaded.problem, task, without, bound,
                                    deadline)
        action = contrast.ground_action(loaded.domain, loaded.problem, without, "--without")
    elif skip and step is not None:
        found = contrast.skip(task, step)
        action = task.steps[step]
    else:
        from aspexplain.errors import UsageError

        raise UsageError("whynot needs one question: instead=B with a step, without=B, or "
                         "skip=True with a step")
    return WhyNot(found, verdict_text(found, task, lexicon, action), b_answer)


def whynot(domain: Source, problem: Source, plan: Source, step: int | str | None = None, *,
           instead: str | None = None, without: str | None = None, skip: bool = False,
           max_steps: int | None = None, lexicon: Source | None = None,
           timeout: float | None = None) -> WhyNot:
    """Answer a contrastive question about a valid plan (inputs as for `explain`): "why not
    `instead` (an action such as '(MoveOfficeLab)') at `step`?", "why not without the action
    `without`?", or with `skip=True`, "why not without `step`?". `step` is a number or the
    step's text, as `aspexplain why` takes it. Plans have at most `max_steps` steps in all
    (default 100). Returns a `WhyNot`: `verdict`, `text`, `contrast` (the plans) and
    `to_json()`."""
    from aspexplain.planning.reachable import WHYNOT_SEQUENTIAL, refuse_temporal
    from aspexplain.words.why import step_number

    deadline = Deadline(_time_limit(timeout))
    loaded = load(domain, problem, plan, deadline=deadline)
    refuse_temporal(loaded.domain, WHYNOT_SEQUENTIAL)  # before its plan is checked
    validate(loaded.task, loaded.plan_name)
    number = None if step is None else step_number(loaded.task, str(step))
    return whynot_loaded(loaded, find_lexicon(loaded, lexicon), number, instead=instead,
                         without=without, skip=skip, max_steps=max_steps, deadline=deadline)

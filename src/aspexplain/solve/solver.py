"""The one module that talks to clingo: ground the encodings on an instance, read the answers.

Everything it takes and returns is plain typed Python (facts, step numbers); no `clingo.Symbol`
leaves it.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path
from typing import Any, NamedTuple

import clingo

from aspexplain.deadline import Deadline, grounding_estimate
from aspexplain.solve.encodings import encoding
from aspexplain.solve.instance import fact_term, is_temporal
from aspexplain.solve.plan_uses import plan_uses, uses_facts
from aspexplain.solve.questions import Question, Reuse
from aspexplain.solve.windows import TemporalLinks, Windows, read_temporal_links, read_windows
from aspexplain.task.model import Atom, Fact, Task


def _on_message(code: clingo.MessageCode, message: str) -> None:
    # An unsafe or ill-formed program, or an undefined atom, is a bug of ours: tests fail on it.
    # logging is imported here, as it is needed: importing it costs start-up time every run.
    import logging

    logging.getLogger("aspexplain.clingo").warning("clingo %s: %s", code.name, message.strip())


def _root(instance: str, name: str) -> Path:
    """The encoding `name` for the instance's semantics: a temporal plan's are temporal_*.lp
    (design-temporal.md), over its happenings."""
    return encoding("temporal_" + name if is_temporal(instance) else name)


def _control(arguments: list[str], root: Path, program: str) -> clingo.Control:
    control = clingo.Control(arguments, logger=_on_message)
    control.load(str(root))
    control.add("base", [], program)
    control.ground([("base", [])])
    return control


_solving: list[clingo.Control] = []  # the control whose solve runs in this thread, if any
_interrupted = [False]


def interrupt() -> bool:
    """For the program's SIGINT handler: stop the solve that runs in this thread, if any, and
    say whether there was one. A KeyboardInterrupt raised inside a solve, in one of the calls
    clingo makes into Python (each model, and the statistics at its end), makes clingo end the
    process ("error in SolveEventHandler::on_statistics going to terminate", exit 1). So the
    solve is stopped instead, and KeyboardInterrupt is raised as it returns (solve_here).
    Every solve runs in this thread (_solve_by), so each can be stopped so."""
    if not _solving:
        return False
    _interrupted[0] = True
    _solving[-1].interrupt()
    return True


def solve_here(control: clingo.Control, **arguments: Any) -> clingo.SolveResult:
    """control.solve(**arguments) in this thread, raising KeyboardInterrupt if `interrupt`
    stopped it."""
    _solving.append(control)
    try:
        result = control.solve(**arguments)
    finally:
        _solving.pop()
    if _interrupted[0]:
        _interrupted[0] = False
        raise KeyboardInterrupt
    return result


def _question_term(question: Question) -> str:
    fact, step = question
    return f"{'none' if fact is None else fact_term(fact)},{step}"


def _solve_by(control: clingo.Control, deadline: Deadline,
              **arguments: Any) -> clingo.SolveResult | None:
    """control.solve(**arguments) in this thread (solve_here), stopped when the deadline
    passes; None then, or when it had passed before.

    A timer thread interrupts the solve: Control.interrupt may be called from any thread,
    and clingo lets go of the GIL while it solves. (An asynchronous solve waited on with a
    timeout took about a tenth more time on termes p04: each model was handed over from
    clingo's thread.) If the timer fires just after the solve returned, the interrupt would
    stop this control's next solve as it starts; but the timer fires only once the deadline
    has passed (what is left only shrinks), and then no next solve is started."""
    left = deadline.left()
    if left is None:
        return solve_here(control, **arguments)
    if left <= 0:
        return None
    import threading  # only a run with a time limit needs it: it is not imported otherwise

    timer = threading.Timer(left, control.interrupt)
    timer.daemon = True
    timer.start()
    try:
        result = solve_here(control, **arguments)
    finally:
        timer.cancel()
    return None if result.interrupted else result


CHUNK = 2000  # candidates grounded together by decide: see there
# Candidates grounded together by witness_steps, which solves once per question, not once per
# step, so smaller chunks pay: on termes p04's 2,050 questions, --why's witnesses took 7.4 s
# in one program, 5.3-6.2 s in chunks of 250, 5.9 of 500, 6.5 of 1,000 and 6.0-7.1 of 60 or
# 125 (one or two runs each, by hand).
WITNESS_CHUNK = 250


def decide(instance: str, questions: Sequence[Question], deadline: Deadline,
           progress: Callable[[], None] = lambda: None,
           reuse: Reuse | None = None,
           specialise: Callable[[frozenset[Atom]], str] | None = None
           ) -> dict[Question, bool]:
    """Answer the questions, one solve per step, the steps in the order first asked.

    Without `reuse` (the plain search): under the assumption start(T), the brave consequences
    over negate/2 are exactly the questions about step T whose answer is yes; each model
    witnesses at least one new one, and the last call proves there are no more.

    With `reuse`, a step's questions that an earlier witness settles are assumed false, and
    each model found (asp/witness.lp: a question with its kept steps) is handed to `reuse`,
    which says which other open questions of the step it witnesses too; those are added as
    nogoods in the same solve, which ends when no open question is left that has a witness.

    The steps are grounded in chunks, in that order, each of at least CHUNK candidates (the
    last may have fewer), one program each. Every solve propagates the whole program, and a
    step's candidates put atoms in it that every other step's solve must set false: on termes
    p04, a solve took 2.1 ms with all 7,406 candidates grounded and 0.27 ms with its own
    step's 24 (the medians of a dozen). Grounding the plan again for each chunk costs less
    than that saves there: explaining it took 4.3-4.5 s with one chunk, 3.3-3.8 s with chunks
    of 1,000 candidates, 3.1-3.8 s of 2,000 and 3.2-3.3 s of 3,000 (three runs each, by hand).

    `specialise`, given the atoms a chunk's questions negate, writes the instance for the runs
    of that chunk alone (instance.instance_facts with `flips`), grounded in place of
    `instance`.

    When the deadline passes, a question already witnessed is yes; the others of that step are
    missing from the result, as are those of the steps after it.
    """
    answers: dict[Question, bool] = {}
    for chunk in _chunks(questions):
        text = _chunk_instance(instance, specialise,
                               [question for _, asked in chunk for question in asked])
        if not _decide_chunk(text, chunk, deadline, progress, reuse, answers):
            break
    return answers


def _chunk_instance(instance: str, specialise: Callable[[frozenset[Atom]], str] | None,
                    questions: Iterable[Question]) -> str:
    """The instance a chunk of `questions` grounds: `specialise`'s for the atoms they negate,
    or `instance` without it."""
    if specialise is None:
        return instance
    return specialise(frozenset(fact.atom for fact, _ in questions if fact is not None))


def _chunks(questions: Sequence[Question],
            least: int = CHUNK) -> list[list[tuple[int, list[Question]]]]:
    """The questions by step, the steps in the order first asked, cut into chunks of at
    least `least` questions (the last may have fewer): what one program is grounded for."""
    by_step: dict[int, list[Question]] = {}
    for question in questions:
        by_step.setdefault(question[1], []).append(question)
    chunks: list[list[tuple[int, list[Question]]]] = [[]]
    size = 0
    for step, asked in by_step.items():
        if size >= least:
            chunks.append([])
            size = 0
        chunks[-1].append((step, asked))
        size += len(asked)
    return chunks if chunks[0] else []


def _decide_chunk(instance: str, chunk: list[tuple[int, list[Question]]], deadline: Deadline,
                  progress: Callable[[], None], reuse: Reuse | None,
                  answers: dict[Question, bool]) -> bool:
    """decide's work on one chunk of steps (each with its questions), into `answers`;
    whether it all finished."""
    facts = "".join(f"candidate({_question_term(q)}).\n" for _, asked in chunk for q in asked)
    if not deadline.affords(grounding_estimate(instance + facts)):
        return False
    if reuse is None:
        control = _control(["--enum-mode=brave", "--models=0"], _root(instance, "decide.lp"),
                           instance + facts)

        def solve_step(step: int, asked: list[Question]) -> tuple[set[Question], bool]:
            return _step_brave(control, step, asked, deadline)
    else:
        pool = reuse
        control = _control(["--models=0"], _root(instance, "witness.lp"), instance + facts)
        steps = _kept_steps(control)

        def solve_step(step: int, asked: list[Question]) -> tuple[set[Question], bool]:
            return _step_reusing(control, step, asked, deadline, pool, steps)

    for step, asked in chunk:
        yes, finished = solve_step(step, asked)
        for question in asked:
            if question in yes or finished:
                answers[question] = question in yes
        progress()
        if not finished:
            return False
    return True


def _kept_steps(control: clingo.Control) -> dict[clingo.Symbol, int]:
    """The step of each kept/1 atom of the program, to look a model's symbols up in: reading
    a symbol's name, arguments and number is a call into clingo each, and a model shows
    hundreds of kept/1."""
    return {a.symbol: a.symbol.arguments[0].number
            for a in control.symbolic_atoms.by_signature("kept", 1)}


def _start(step: int) -> clingo.Symbol:
    return clingo.Function("start", [clingo.Number(step)])


def _step_brave(control: clingo.Control, step: int, asked: list[Question],
                deadline: Deadline) -> tuple[set[Question], bool]:
    """The plain search for one step: the brave consequences over negate/2 under start(T)."""
    witnessed: set[str] = set()

    def keep(model: clingo.Model) -> None:
        witnessed.update(str(symbol) for symbol in model.symbols(shown=True))

    finished = _enumerate(control, [(_start(step), True)], keep, deadline)
    return {q for q in asked if f"negate({_question_term(q)})" in witnessed}, finished


def _step_reusing(control: clingo.Control, step: int, asked: list[Question],
                  deadline: Deadline, reuse: Reuse,
                  steps: dict[clingo.Symbol, int]) -> tuple[set[Question], bool]:
    """The questions of one step that are yes, and whether the search finished."""
    if deadline.passed():
        return set(), False
    yes = reuse.settle(asked, deadline.passed)
    open_questions = [q for q in asked if q not in yes]
    if not open_questions:
        return yes, True
    terms = {clingo.parse_term(f"negate({_question_term(q)})"): q for q in asked}
    negate = {q: term for term, q in terms.items()}

    def keep(model: clingo.Model) -> None:
        # one lookup a symbol: hashing a Symbol is a call into clingo (0.6 ms a model of 300
        # kept/1 with `in` and then [], 0.25 ms so)
        found, question = [], None
        step_of, question_of = steps.get, terms.get
        for symbol in model.symbols(shown=True):
            j = step_of(symbol)
            if j is None:
                question = question_of(symbol, question)
            else:
                found.append(j)
        assert question is not None  # witness.lp shows the one negate/2 of every model
        kept = tuple(sorted(found))
        others = (q for q in open_questions if q not in yes and q != question)
        witnessed = {question} | reuse.found(question, kept, others)
        yes.update(witnessed)
        # in the order asked, not a set's: that follows the hash of the facts' text, which
        # changes from run to run, and with it clasp's search (termes p04: 555 to 637 models)
        for q in asked:
            if q in witnessed:
                model.context.add_nogood([(negate[q], True)])

    assumptions = [(_start(step), True)] + [(negate[q], False) for q in asked if q in yes]
    return yes, _enumerate(control, assumptions, keep, deadline)


def _enumerate(control: clingo.Control, assumptions: list[tuple[clingo.Symbol, bool]],
               on_model: Callable[[clingo.Model], None], deadline: Deadline) -> bool:
    """Enumerate under the assumptions; False when the deadline cut it short."""
    return _solve_by(control, deadline, assumptions=assumptions, on_model=on_model) is not None


def _single_model(control: clingo.Control) -> list[clingo.Symbol]:
    symbols: list[clingo.Symbol] = []

    def keep(model: clingo.Model) -> None:
        symbols[:] = model.symbols(shown=True)

    result = solve_here(control, on_model=keep)
    if not result.satisfiable:
        raise RuntimeError("the encoding has no answer set: a bug in aspexplain's encodings")
    return symbols


def link_windows(task: Task, instance: str, demanders: Iterable[tuple[Fact, int]]) -> Windows:
    """E-links, D-links (as producer windows) and causal links, given the demanders."""
    # sorted as text: comparing Facts field by field took 1.4 s for 54k demanders
    demander_facts = "".join(sorted(f"demander({fact_term(f)},{t}).\n" for f, t in demanders))
    if task.adl:
        fired, uses = plan_uses(task)
        instance = _links_read(instance, fired) + uses_facts(fired, uses)
    control = _control([], encoding("link_windows.lp"), instance + demander_facts)
    return read_windows(task, map(str, _single_model(control)))


# what asp/link_windows.lp does not read of an ADL instance: the formulas and the conditions,
# for which it reads the plan's run instead (fired/2 and uses/2, plan_uses.py). On miconic p05
# they are 90,000 of the instance's 100,000 facts, and clingo parsed and grounded them there
# for nothing: 0.5 s of its 20.
_NOT_READ_BY_LINKS = ("formula(", "part(", "pre_formula(", "goal_formula(", "cond(",
                      "cond_pre(", "cond_formula(")
_EFFECTS = ("cond_add(", "cond_del(")


def _links_read(instance: str, fired: set[tuple[int, int]]) -> str:
    """An ADL instance without the facts asp/link_windows.lp does not read: it reads an
    effect's cond_add/3 and cond_del/3 only where fired/2 says it fired in the plan's run
    (lib/basics.lp), and airport p05's steps fire 234 of their 7,653 effects."""
    kept = []
    for line in instance.splitlines(keepends=True):
        if line.startswith(_NOT_READ_BY_LINKS):
            continue
        if line.startswith(_EFFECTS):
            # cond_add(E,"atom",T).: E before the first comma, T after the last
            effect = int(line[9:line.index(",")]), int(line[line.rindex(",") + 1:-3])
            if effect not in fired:
                continue
        kept.append(line)
    return "".join(kept)


def temporal_links(task: Task, instance: str, demanders: Iterable[tuple[Fact, int]],
                   support: str = "") -> TemporalLinks:
    """A temporal plan's E-links, D-links and causal links (asp/temporal_links.lp), given
    the demanders and, for formulas, the facts their support uses (support/2)."""
    demander_facts = "".join(sorted(f"demander({fact_term(f)},{t}).\n" for f, t in demanders))
    control = _control([], encoding("temporal_links.lp"), instance + demander_facts + support)
    return read_temporal_links(task, map(str, _single_model(control)))


def plan_uses_asp(instance: str) -> str:
    """fired/2 and uses/2 of the plan's run by asp/plan_uses.lp, one fact a line, sorted."""
    control = _control([], encoding("plan_uses.lp"), instance)
    return "".join(sorted(f"{symbol}.\n" for symbol in _single_model(control)))


def omittable(instance: str, steps: Sequence[int], deadline: Deadline) -> dict[int, bool]:
    """For each step: does some valid subsequence of the plan leave it out?

    One solve per step, assuming in(T) false. A model is a valid subsequence, and every step
    it leaves out (its superfluous/1) is superfluous too, so those are not asked again
    (termes p04 has 171 superfluous steps)."""
    if not steps or not deadline.affords(grounding_estimate(instance)):
        return {}
    control = _control([], _root(instance, "superfluous.lp"), instance)
    answers: dict[int, bool] = {}
    left_out: list[clingo.Symbol] = []

    def keep(model: clingo.Model) -> None:
        left_out[:] = model.symbols(shown=True)

    for step in steps:
        if step in answers:
            continue
        left_out.clear()
        result = _solve_by(control, deadline,
                           assumptions=[(clingo.Function("in", [clingo.Number(step)]), False)],
                           on_model=keep)
        if result is None:
            break
        answers[step] = bool(result.satisfiable)
        answers.update((symbol.arguments[0].number, True) for symbol in left_out)
    return {step: answers[step] for step in steps if step in answers}


# the CPU seconds of each solve _last_model makes (witness_steps, the shortest subsequences),
# appended while a caller sets this to a list: benchmarks/run.py's phases part
solve_seconds: list[float] | None = None


def _last_model(control: clingo.Control, assumptions: list[tuple[clingo.Symbol, bool]],
                deadline: Deadline) -> tuple[list[clingo.Symbol] | None, bool]:
    """The shown atoms of the last model found (with an optimisation, the best so far), and
    whether the search finished (so that, when optimising, that model is optimal)."""
    last: list[list[clingo.Symbol]] = []

    def keep(model: clingo.Model) -> None:
        last[:] = [list(model.symbols(shown=True))]

    timed = solve_seconds
    started = time.process_time() if timed is not None else 0.0
    finished = _solve_by(control, deadline, assumptions=assumptions, on_model=keep) is not None
    if timed is not None:
        timed.append(time.process_time() - started)
    return (last[0] if last else None), finished


def witness_steps(instance: str, questions: Sequence[Question], shortest: bool,
                  deadline: Deadline,
                  specialise: Callable[[frozenset[Atom]], str] | None = None
                  ) -> dict[Question, tuple[int, ...]]:
    """For each question that is a demander, the kept steps of one answer set of the
    counterfactual search (asp/witness.lp); with `shortest`, of one with the fewest kept steps
    (asp/shortest_witness.lp), proven so. One solve per question, assuming its negate/2, in
    programs grounded for a chunk of questions each, as `decide` does (and for its reason).
    A question is missing from the result when it has no witness or the deadline passed.
    `specialise` writes a chunk's instance, as for `decide`."""
    root = _root(instance, "shortest_witness.lp" if shortest else "witness.lp")
    arguments = ["--opt-mode=opt"] if shortest else ["--models=1"]
    found: dict[Question, tuple[int, ...]] = {}
    for chunk in _chunks(questions, WITNESS_CHUNK):
        asked = [question for _, of_step in chunk for question in of_step]
        facts = "".join(f"candidate({_question_term(q)}).\n" for q in asked)
        text = _chunk_instance(instance, specialise, asked)
        if not deadline.affords(grounding_estimate(text + facts)):
            break
        control = _control(arguments, root, text + facts)
        steps = _kept_steps(control)
        for question in asked:
            negate = clingo.parse_term(f"negate({_question_term(question)})")
            symbols, finished = _last_model(control, [(negate, True)], deadline)
            if not finished:
                return found
            if symbols is not None:
                found[question] = tuple(sorted(
                    j for j in map(steps.get, symbols) if j is not None))
    return found


def shortest_subsequence(instance: str, steps: int,
                         deadline: Deadline) -> tuple[tuple[int, ...], bool]:
    """The steps of a shortest valid subsequence of the plan of `steps` steps (asp/minimize.lp),
    and whether it is proven shortest; when the deadline passes first, the shortest found so
    far (the plan itself when none was found: a valid plan is its own valid subsequence)."""
    control = _control(["--opt-mode=opt"], _root(instance, "minimize.lp"), instance)
    symbols, finished = _last_model(control, [], deadline)
    if symbols is None:
        if finished:
            raise RuntimeError("a valid plan has no valid subsequence: a bug in minimize.lp")
        return tuple(range(steps)), False
    return tuple(sorted(s.arguments[0].number for s in symbols if s.name == "in")), finished


def subsequence_without(instance: str, step: int) -> tuple[int, ...]:
    """The steps of a shortest valid subsequence of the plan that leaves out `step` (a
    superfluous step: one exists), from asp/minimize.lp with `step` assumed out."""
    control = _control(["--opt-mode=opt"], _root(instance, "minimize.lp"), instance)
    symbols, _ = _last_model(control, [(clingo.Function("in", [clingo.Number(step)]), False)],
                             Deadline(None))
    if symbols is None:
        raise RuntimeError(f"step {step} is not superfluous: a bug in aspexplain")
    return tuple(sorted(s.arguments[0].number for s in symbols if s.name == "in"))


class Searched(NamedTuple):
    """What incremental_plan found: the action numbers of the plan's steps (None: no plan),
    its cost as the instance counts it (scaled cost/2; without costs, its steps), whether
    the search finished (False: the deadline passed first), and whether it proved that no
    plan is cheaper (without costs: shorter) than the one found."""

    steps: list[int] | None
    cost: int
    finished: bool
    proven: bool


def incremental_plan(instance: str, max_steps: int, deadline: Deadline,
                     longest: Callable[[int], int | None] | None = None) -> Searched:
    """A shortest plan for a planning instance (asp/plan.lp), by clingo's multi-shot solving
    over a growing horizon, as its incremental mode (and asp/incremental.py) does: ground
    base and check(0), solve with query(0); then release query(t-1), ground step(t) and
    check(t), solve with query(t). The first horizon that has a model is the fewest steps.

    With costs (`longest`, given the instance's cost/2), each horizon's model is the cheapest
    plan of that many steps (lib/plan_cost.lp's #minimize), and the search goes on: a plan
    cheaper than the best cost B found has at most longest(B) steps (None: no bound, where
    actions cost 0), so the horizons up to that bound, and up to max_steps, are solved with
    cheaper(t,B) grounded: only a plan that costs less than B is a model there. The last
    plan found is the cheapest of at most max_steps steps; it is proven the cheapest of all
    when the bound stopped the search before max_steps did. Past the deadline, the best plan
    found so far is returned, unproven."""
    # with costs every model counts: each improves on the last, until the optimum is proven
    control = clingo.Control(["--models=1" if longest is None else "--models=0",
                              "--opt-mode=opt"], logger=_on_message)
    control.load(str(encoding("plan.lp")))  # what asp/incremental.py runs on the command line
    control.add("base", [], instance)
    parts: list[tuple[str, Sequence[clingo.Symbol]]] = [("base", [])]
    found: list[tuple[list[int], int]] = []  # each model, improving

    def keep(model: clingo.Model) -> None:
        at: dict[int, int] = {}
        for symbol in model.symbols(shown=True):
            action, time_ = symbol.arguments
            at[time_.number] = action.number
        cost = model.cost[0] if longest is not None and model.cost else len(at)
        found.append(([at[k] for k in sorted(at)], cost))

    def best(finished: bool, proven: bool) -> Searched:
        steps, cost = found[-1] if found else (None, 0)
        return Searched(steps, cost, finished, proven and steps is not None)

    for t in range(max_steps + 1):
        if found:
            assert longest is not None
            reach = longest(found[-1][1])
            if reach is not None and t > reach:
                return best(True, True)  # no cheaper plan has t steps or more
        if deadline.passed():
            return best(False, False)
        horizon = clingo.Number(t)
        if t > 0:
            control.release_external(clingo.Function("query", [clingo.Number(t - 1)]))
            parts.append(("step", [horizon]))
        parts.append(("check", [horizon]))
        if found:
            parts.append(("cheaper", [horizon, clingo.Number(found[-1][1])]))
        control.ground(parts)
        parts = []
        control.assign_external(clingo.Function("query", [horizon]), True)
        result = _solve_by(control, deadline, on_model=keep)
        if result is None:
            return best(False, False)
        if found and longest is None:
            return best(True, True)  # without costs the first plan is the shortest
    if found:
        assert longest is not None
        reach = longest(found[-1][1])
        return best(True, reach is not None and reach <= max_steps)
    return best(True, False)

"""Decide every demander question and every superfluous step, exactly, mostly without search.

The ASP search (solver.decide, solver.omittable) is the decision procedure. Before asking it, a
question goes through sound tests that settle almost all of them in bulk:

- Relevance. Let e hold before step t and let consumed(t) be the preconditions of the steps
  after t and the goal facts. If neither e nor its negation is consumed, the runs from s_t and
  from s_t with e negated pass the same conditions: e demands t exactly when t is droppable
  (the later steps reach the goal from s_t itself). If only the negation is not consumed, a run
  that works with e negated also works without the negation, so e demands t only if t is
  droppable.
- Refutation. The relaxed run goes through the later steps in order and fires each step whose
  preconditions are all in a set of literals, adding its effects and removing nothing. Any
  real run of a subsequence only ever holds literals of that set, so if the goal is not in the
  final set, no subsequence reaches it. A cheaper bound comes first: steps that fire only
  because of a literal l come at or after the first later step that consumes l, so a missing
  goal fact whose last producer is earlier refutes l at once.
- Witness. The greedy run executes the later steps in order, skipping any that is not
  applicable; if it reaches the goal, it is a subsequence that does.
- Shared prefixes. The relaxed and greedy runs with one fact negated run exactly as the runs
  from s_t until the first step that reads the fact's atom (or, for the greedy run, until a
  step it runs writes the atom, after which the two runs are equal). So the runs from s_t are
  made once per step, keeping the literals before each later step, and each question's runs
  start at that first reader: one run per step t, and per question only the part that differs.
  The relaxed run from s_t is made only as far as a test asks (StripsRuns.relaxed_without): the
  missing goal facts that the refutation bounds by (the two whose last producers come first)
  are known once the run is past those producers (StripsStep._missing), and the questions those
  bounds leave open first read their atom before those producers.
- Reused witnesses (reuse.py). What is left goes to the search, one step at a time, the
  latest steps first; each witness it finds is tried, as a greedy run over its kept steps, on
  the other questions of that step and of the steps asked after it. A run that reaches the
  goal is itself a witness, so only yes answers are taken from it.
- Necessity (superfluous steps, in runs/necessity.py). A step is in every valid subsequence if it
  is the only step that can give a literal to a consumer that is itself in every valid
  subsequence (the goal, or such a step): the only achiever before the consumer, or after the
  last necessary step that makes the literal false. Such a step is never superfluous.

The numbered task and its runs (literals as integers, states as bits) are in runs/: the tests
above are asked of them through one interface (runs/protocol.py), written once here for every
semantics. runs_for picks the semantics of a task: STRIPS (runs/strips.py), or beyond it
(formulas, conditional effects: runs/adl.py, which says how each test is extended and why it
stays sound).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Container

from aspexplain.deadline import Deadline
from aspexplain.decide.decided import Decisions
from aspexplain.decide.reuse import WitnessPool
from aspexplain.decide.superfluous import decide_superfluous
from aspexplain.solve import solver
from aspexplain.solve.instance import Specialised
from aspexplain.solve.questions import Question
from aspexplain.task.model import Atom, Task
from aspexplain.task.runs import Runs, StepTests, runs_for


def decide_all(task: Task, instance: str, shortcuts: bool = True, deadline: Deadline | None = None,
               progress: Callable[[int, int], None] = lambda done, total: None,
               decisions: Decisions | None = None,
               steps: Container[int] | None = None) -> Decisions:
    """Every demander of every step, and every superfluous step, into `decisions` (which the
    deadline may look at while they are found). With `steps`, only the questions about those
    steps (parallel.py gives each worker its share of them)."""
    deadline = deadline or Deadline(None)
    lits = runs_for(task, deadline)
    pool = WitnessPool(lits) if shortcuts else None
    decisions = Decisions() if decisions is None else decisions
    paths = decisions.paths
    open_questions: list[Question] = []
    waiting: dict[int, tuple[StepTests, list[int], list[int]]] = {}  # droppability asked of ASP
    droppable: dict[int, bool] = {}
    consumed = set(lits.goal)
    for t, state, bits in lits.states_backwards():
        if steps is not None and t not in steps:
            consumed.update(lits.pre[t])
            continue
        if deadline.passed():
            decisions.unexamined_steps.add(t)
            consumed.update(lits.pre[t])
            continue
        if not shortcuts:
            open_questions.append((None, t))
            open_questions += [(lits.fact_of[e], t) for e in sorted(state)]
            consumed.update(lits.pre[t])
            continue
        step = lits.step(bits, t)
        if pool is not None:
            pool.states[t] = bits
        late = False
        for asked, negation in enumerate(step.worth_asking(consumed, state)):
            # a step can hold thousands of questions, each a run over the later steps: past
            # the deadline, the rest go to the search, which leaves them undecided
            late = late or (asked % 32 == 31 and deadline.passed())
            answer = None if late else step.demands(negation)
            if answer is None:
                open_questions.append((lits.fact_of[negation ^ 1], t))
            else:
                paths["greedy" if answer else "relaxed"] += 1
                if answer:
                    decisions.demanders.add((lits.fact_of[negation ^ 1], t))
        if step.droppable is not False:
            # only facts whose negation nothing later reads are left, and they hinge on this
            follow = [e for e in state if e ^ 1 not in consumed]
            exact = [e for e in follow if e not in consumed]
            only_if = [e for e in follow if e in consumed]
            if step.droppable is None:
                open_questions.append((None, t))
                waiting[t] = (step, exact, only_if)
            else:
                droppable[t] = True
                paths["greedy"] += 1
                open_questions += _droppable_step(lits, step, exact, only_if, decisions,
                                                  deadline)
        else:
            droppable[t] = False
            paths["relaxed"] += 1
        consumed.update(lits.pre[t])
        progress(lits.n - t, 2 * lits.n)
    steps_to_search = max(len({t for _, t in open_questions}), 1)
    finished = 0

    def solved() -> None:
        nonlocal finished
        finished += 1
        progress(lits.n + lits.n * finished // steps_to_search, 2 * lits.n)

    written = Specialised(task, instance)

    def instance_for(flips: frozenset[Atom]) -> str:
        # past the deadline the program is not grounded: its instance need not be written
        return instance if deadline.passed() else written(flips)

    answers = solver.decide(instance, open_questions, deadline, solved, pool, instance_for)
    answered = len(answers)  # the answers are those of the questions asked
    later: list[Question] = []
    for question in open_questions:
        fact, t = question
        answer = answers.get(question)
        if fact is None:
            if answer is None:
                _, exact, only_if = waiting.get(t, (None, [], []))
                decisions.undecided.update((lits.fact_of[e], t) for e in exact + only_if)
            else:
                droppable[t] = answer
                if answer and t in waiting:
                    step, exact, only_if = waiting[t]
                    later += _droppable_step(lits, step, exact, only_if, decisions, deadline)
        elif answer is None:
            decisions.undecided.add((fact, t))
        elif answer:
            decisions.demanders.add((fact, t))
    answers = solver.decide(instance, later, deadline, reuse=pool, specialise=instance_for)
    _count_search(paths, pool, answered + len(answers))
    for question in later:
        fact, t = question
        assert fact is not None
        answer = answers.get(question)
        if answer is None:
            decisions.undecided.add((fact, t))
        elif answer:
            decisions.demanders.add((fact, t))
    decide_superfluous(lits, lambda: instance_for(frozenset()), shortcuts, droppable, decisions,
                       deadline, steps)
    return decisions


def _count_search(paths: Counter[str], pool: WitnessPool | None, answered: int) -> None:
    """Of the questions the search stage answered, those a reused witness settled and the
    rest, which a solve did."""
    reused = pool.reused if pool is not None else 0
    paths["reuse"] += reused
    paths["search"] += answered - reused


def _droppable_step(lits: Runs, step: StepTests, exact: list[int], only_if: list[int],
                    decisions: Decisions, deadline: Deadline) -> list[Question]:
    """Settle the facts relevance ties to a droppable step; return what needs search (and,
    past the deadline, what is left)."""
    t = step.t
    paths = decisions.paths
    paths["relevance"] += len(exact)
    decisions.demanders.update((lits.fact_of[e], t) for e in exact)
    if deadline.passed():
        return [(lits.fact_of[e], t) for e in only_if]
    reached, read = lits.greedy_reads(step.bits, range(t + 1, lits.n), t)
    questions: list[Question] = []
    late = False
    for asked, e in enumerate(only_if):
        if reached and not read >> e & 1:
            # the greedy witness never reads e, so it works with e negated too
            decisions.demanders.add((lits.fact_of[e], t))
            paths["greedy"] += 1
            continue
        late = late or (asked % 32 == 31 and deadline.passed())
        if late:
            questions.append((lits.fact_of[e], t))
            continue
        answer = step.demands(e ^ 1)
        if answer is None:
            questions.append((lits.fact_of[e], t))
        else:
            paths["greedy" if answer else "relaxed"] += 1
            if answer:
                decisions.demanders.add((lits.fact_of[e], t))
    return questions

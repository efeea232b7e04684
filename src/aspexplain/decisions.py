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
  The relaxed run from s_t is made only as far as a test asks (Literals.relaxed_without): the
  missing goal facts that the refutation bounds by (the two whose last producers come first)
  are known once the run is past those producers (_Step._missing), and the questions those
  bounds leave open first read their atom before those producers.
- Reused witnesses (reuse.py). What is left goes to the search, one step at a time, the
  latest steps first; each witness it finds is tried, as a greedy run over its kept steps, on
  the other questions of that step and of the steps asked after it. A run that reaches the
  goal is itself a witness, so only yes answers are taken from it.
- Necessity (superfluous steps, in necessity.py). A step is in every valid subsequence if it
  is the only step that can give a literal to a consumer that is itself in every valid
  subsequence (the goal, or such a step): the only achiever before the consumer, or after the
  last necessary step that makes the literal false. Such a step is never superfluous.

The numbered task and its runs (literals as integers, states as bits) are in literals.py.

Beyond STRIPS (formulas, conditional effects), the task-level guard `task.adl` puts in the
runs of decisions_adl.py, which says how each test is extended and why it stays sound; the
necessity test is switched off there (`Literals.adl`).
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Callable
from typing import Protocol

from aspexplain import solver
from aspexplain.deadline import Deadline
from aspexplain.literals import GreedyTrace, Literals
from aspexplain.necessity import _superfluous
from aspexplain.reuse import WitnessPool
from aspexplain.solver import Question
from aspexplain.task import Fact, Task


class Decisions:
    """What was decided: demanders and superfluous steps, and the questions left undecided.
    Filled in as they are decided (the deadline may look at them meanwhile)."""

    def __init__(self) -> None:
        self.demanders: set[tuple[Fact, int]] = set()
        self.superfluous_steps: set[int] = set()
        self.undecided: set[tuple[Fact, int]] = set()
        self.undecided_steps: set[int] = set()
        self.unexamined_steps: set[int] = set()

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Decisions) and vars(self) == vars(other)

    __hash__ = None  # type: ignore[assignment]  # it changes as questions are decided

    def __repr__(self) -> str:
        return f"Decisions({', '.join(f'{k}={v!r}' for k, v in vars(self).items())})"


class _Step:
    """What the tests need to know about one step t, computed once."""

    LOOKED_AT = 64  # goal literals _missing looks at one by one before it reads them all

    def __init__(self, lits: Literals, bits: int, t: int) -> None:
        self.lits, self.bits, self.t = lits, bits, t
        self.relaxed = lits.relaxed_without(t, bits)
        self._greedy: GreedyTrace | None = None
        self._greedy_asked = False
        self.missing = self._missing()
        # whether the greedy run without step t reaches the goal: not if the relaxed run
        # misses it (the greedy run only ever holds literals the relaxed run holds)
        self.greedy_reaches_goal = not self.missing and lits.greedy_reaches(self.bits, t + 1)
        if self.missing:
            self.droppable: bool | None = False
        else:
            self.droppable = True if self.greedy_reaches_goal else None

    def _missing(self) -> list[tuple[int, int]]:
        """The (at most two) goal facts the relaxed run without step t misses whose last
        producers come first, with those producers: Literals.earliest_missing of the run's
        final literals, with the run made only as far as it takes to tell.

        The relaxed run removes nothing, so a goal literal is in its final literals exactly
        when it is in them after its last producer, or, if no step after t makes it, in s_t.
        Those of s_t come first (their last producers are at most t), all at once; the rest
        are looked at in the order of their last producers, each where its last producer has
        run, until two are missing. In visitall, where the run without t fires no later step
        until the robot comes back to its cell, that is a few steps after t, not the plan's
        end; if that takes many goal literals, the run is made to the end and read as one.
        """
        lits, t = self.lits, self.t
        missing = lits.earliest_missing(lits.goal_bits & ~self.bits & ~lits.made_after[t + 1])
        by_last = lits.goal_by_last
        later = bisect_left(by_last, (t + 1, -1))
        for last, goal in by_last[later:later + self.LOOKED_AT]:
            if len(missing) == 2:
                return missing
            # step `last` makes the goal literal: it holds after it if the step fired
            if not (self.relaxed.fired(last) or self.relaxed.before(last) >> goal & 1):
                missing.append((last, goal))
        if len(missing) == 2 or later + self.LOOKED_AT >= len(by_last):
            return missing
        return lits.earliest_missing(lits.goal_bits & ~self.relaxed.before(lits.n))

    def worth_asking(self, consumed: set[int], state: set[int]) -> list[int]:
        """The negations (consumed later, false in s_t) that `demands` does not refute by its
        first bound alone, found in bulk rather than by a question each.

        With a goal fact g missing from the relaxed run without t, and p its last producer, a
        negation other than g whose first consumer after t comes after p is refuted (see
        `demands`). So only the preconditions of steps t+1..p, and g, are worth asking: when
        those are fewer than the consumed literals, they are what is asked.
        """
        if self.missing:
            last, goal = self.missing[0]
            pre = self.lits.pre
            window = {goal}
            budget = len(consumed)
            for j in range(self.t + 1, last + 1):
                budget -= len(pre[j])
                if budget < 0:
                    break
                window.update(pre[j])
            else:
                return [n for n in sorted(window) if n not in state]
        return [n for n in consumed if n not in state]

    def demands(self, negation: int) -> bool | None:
        """Does the fact negation ^ 1, holding before t, demand t? None: search must tell."""
        lits, t = self.lits, self.t
        first = lits.first_consumer_after(negation, t)
        # facts that fire only thanks to `negation` come from steps >= first
        for last_producer, goal in self.missing:
            if goal != negation:
                if last_producer < first:
                    return False
                break
        return by_the_runs(self, negation)

    def flipped_relaxed_reaches(self, negation: int) -> bool:
        """Whether the relaxed run from s_t with negation ^ 1 negated reaches the goal.

        Up to the first step that reads the atom either way, it fires the steps the run from
        s_t fires, so it starts there, from that run's literals: the negated fact taken out
        (unless a step that fired before put it back) and its negation put in.
        """
        lits, t, run = self.lits, self.t, self.relaxed
        fact = negation ^ 1
        first = min(lits.first_reader_after(fact, t), lits.n)
        literals = run.before(first)
        achievers = lits.achievers[fact]
        back = any(run.fired(j) for j in
                   achievers[bisect_right(achievers, t):bisect_left(achievers, first)])
        if not back:
            literals &= ~(1 << fact)
        literals |= 1 << negation
        return lits.reaches_goal(lits.relaxed_final(literals, first))

    def flipped_greedy_reaches(self, negation: int) -> bool:
        """Whether the greedy run from s_t with negation ^ 1 negated reaches the goal.

        It runs as the greedy run from s_t until a step reads the atom, or one that runs
        writes it (Literals.departure). A write first makes the two runs equal from there on;
        a read first is where it starts, from that run's literals with the fact negated. The
        run from s_t is kept from the second question that gets here (for one alone, the
        question's own run stops early where that run could not: 3SAT's steps ask one each),
        and made only up to the first readers asked about (GreedyTrace); where the two runs
        are one, whether it reaches the goal is known from the start (`greedy_reaches_goal`).
        """
        lits, t = self.lits, self.t
        if self._greedy is None:
            if not self._greedy_asked:
                self._greedy_asked = True
                fact = negation ^ 1
                return lits.greedy_reaches((self.bits & ~(1 << fact)) | 1 << negation, t + 1)
            self._greedy = GreedyTrace(lits, self.bits, t + 1)
        departure = lits.departure(negation ^ 1, t, self._greedy)
        if departure is None:
            return self.greedy_reaches_goal
        first, literals = departure
        return lits.greedy_reaches(literals, first)


class _Runs(Protocol):
    def flipped_relaxed_reaches(self, negation: int) -> bool: ...

    def flipped_greedy_reaches(self, negation: int) -> bool: ...


def by_the_runs(step: _Runs, negation: int) -> bool | None:
    """The end of `demands` (of _Step and decisions_adl.AdlStep): no when the relaxed run with
    the fact negated misses the goal, yes when the greedy run reaches it, else None."""
    if not step.flipped_relaxed_reaches(negation):
        return False
    if step.flipped_greedy_reaches(negation):
        return True
    return None


def decide_all(task: Task, instance: str, shortcuts: bool = True, deadline: Deadline | None = None,
               progress: Callable[[int, int], None] = lambda done, total: None,
               decisions: Decisions | None = None) -> Decisions:
    """Every demander of every step, and every superfluous step, into `decisions` (which the
    deadline may look at while they are found)."""
    deadline = deadline or Deadline(None)
    lits = _literals(task, deadline)
    pool = WitnessPool(lits) if shortcuts else None
    decisions = Decisions() if decisions is None else decisions
    open_questions: list[Question] = []
    waiting: dict[int, tuple[_Step, list[int], list[int]]] = {}  # droppability asked of ASP
    droppable: dict[int, bool] = {}
    consumed = set(lits.goal)
    for t, state, bits in lits.states_backwards():
        if deadline.passed():
            decisions.unexamined_steps.add(t)
            consumed.update(lits.pre[t])
            continue
        if not shortcuts:
            open_questions.append((None, t))
            open_questions += [(lits.fact_of[e], t) for e in sorted(state)]
            consumed.update(lits.pre[t])
            continue
        step = _step(lits, bits, t)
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
            elif answer:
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
                open_questions += _droppable_step(lits, step, exact, only_if, decisions,
                                                  deadline)
        else:
            droppable[t] = False
        consumed.update(lits.pre[t])
        progress(lits.n - t, 2 * lits.n)
    steps_to_search = max(len({t for _, t in open_questions}), 1)
    finished = 0

    def solved() -> None:
        nonlocal finished
        finished += 1
        progress(lits.n + lits.n * finished // steps_to_search, 2 * lits.n)

    answers = solver.decide(instance, open_questions, deadline, solved, pool)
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
    answers = solver.decide(instance, later, deadline, reuse=pool)
    for question in later:
        fact, t = question
        assert fact is not None
        answer = answers.get(question)
        if answer is None:
            decisions.undecided.add((fact, t))
        elif answer:
            decisions.demanders.add((fact, t))
    _superfluous(lits, instance, shortcuts, droppable, decisions, deadline)
    return decisions


def _literals(task: Task, deadline: Deadline | None = None) -> Literals:
    """The numbered task, with the ADL runs when the task goes beyond STRIPS (whose
    compilation polls `deadline`)."""
    if not task.adl:
        return Literals(task)
    from aspexplain.decisions_adl import AdlLiterals  # it builds on Literals

    return AdlLiterals(task, deadline)


def _step(lits: Literals, bits: int, t: int) -> _Step:
    if not lits.adl:
        return _Step(lits, bits, t)
    from aspexplain.decisions_adl import AdlLiterals, AdlStep

    assert isinstance(lits, AdlLiterals)
    return AdlStep(lits, bits, t)  # type: ignore[return-value]  # the same interface


def _droppable_step(lits: Literals, step: _Step, exact: list[int], only_if: list[int],
                    decisions: Decisions, deadline: Deadline) -> list[Question]:
    """Settle the facts relevance ties to a droppable step; return what needs search (and,
    past the deadline, what is left)."""
    t = step.t
    decisions.demanders.update((lits.fact_of[e], t) for e in exact)
    if deadline.passed():
        return [(lits.fact_of[e], t) for e in only_if]
    reached, read = lits.greedy_reads(step.bits, range(t + 1, lits.n))
    questions: list[Question] = []
    late = False
    for asked, e in enumerate(only_if):
        if reached and not read >> e & 1:
            # the greedy witness never reads e, so it works with e negated too
            decisions.demanders.add((lits.fact_of[e], t))
            continue
        late = late or (asked % 32 == 31 and deadline.passed())
        if late:
            questions.append((lits.fact_of[e], t))
            continue
        answer = step.demands(e ^ 1)
        if answer is None:
            questions.append((lits.fact_of[e], t))
        elif answer:
            decisions.demanders.add((lits.fact_of[e], t))
    return questions

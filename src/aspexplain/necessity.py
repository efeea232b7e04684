"""Superfluous steps: which steps some valid subsequence of the whole plan leaves out.

Split from decisions.py, which calls `_superfluous` once its questions are answered. The
sound shortcuts it uses are decisions.py's (see its docstring): necessity, below, proves a
step is in every valid subsequence; a step the search found droppable, or whose greedy run
without it reaches the goal, is superfluous; the relaxed run without it refutes; the rest go
to the ASP search (solver.omittable).
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right, insort
from typing import TYPE_CHECKING

from aspexplain import solver
from aspexplain.deadline import Deadline
from aspexplain.literals import Literals, bits_of

if TYPE_CHECKING:
    from aspexplain.decisions import Decisions


def _necessary_steps(lits: Literals, deadline: Deadline) -> set[int]:
    """Steps in every valid subsequence of the plan (see Necessity above), as a fixpoint.

    The queue holds (consumer, literal) pairs. For each literal, its achievers and its
    necessary achievers are sorted lists, so that the last necessary step before a consumer
    that makes the literal false, and the achievers after it, are two bisections. When a step
    becomes necessary, only the readers between it and the next necessary step with the same
    effect see a new "last step that makes it false", so only they are asked again. Every
    step added is necessary whatever is added later, so a deadline may stop the fixpoint
    early and leave a smaller, still sound, set.

    Off for ADL tasks (the empty set, which is sound): a disjunctive precondition needs no
    one literal, and a conditional effect that makes a literal false in the plan may not
    fire in another subsequence.
    """
    if lits.adl:
        return set()
    achievers = lits.achievers
    # the readers of each literal: its consumers, and the goal (at n) for a goal literal
    readers = [[*consumers, lits.n] if literal in lits.goal_set else consumers
               for literal, consumers in enumerate(lits.consumers)]
    necessary_achievers: list[list[int]] = [[] for _ in range(2 * len(lits.atoms))]
    necessary: set[int] = set()
    queue = [(lits.n, literal) for literal in lits.goal]
    polls = 0
    while queue:
        polls += 1
        if polls % 1024 == 0 and deadline.passed():
            break
        consumer, literal = queue.pop()
        falsifiers = necessary_achievers[literal ^ 1]
        i = bisect_left(falsifiers, consumer)
        after = falsifiers[i - 1] if i else -1
        if after < 0 and literal in lits.init:
            continue
        options = achievers[literal]
        first, last = bisect_right(options, after), bisect_left(options, consumer)
        if last - first != 1 or options[first] in necessary:
            continue
        step = options[first]
        necessary.add(step)
        queue += [(step, p) for p in lits.pre[step]]
        for effect in lits.eff[step]:
            mine = necessary_achievers[effect]
            insort(mine, step)
            k = bisect_right(mine, step)
            until = mine[k] if k < len(mine) else lits.n
            # what the new step makes false may now need an achiever after it
            affected = readers[effect ^ 1]
            lo, hi = bisect_right(affected, step), bisect_right(affected, until)
            queue += [(c, effect ^ 1) for c in affected[lo:hi]
                      if c == lits.n or c in necessary]
    return necessary


def _superfluous(lits: Literals, instance: str, shortcuts: bool, droppable: dict[int, bool],
                 decisions: Decisions, deadline: Deadline) -> None:
    """Steps some valid subsequence of the whole plan leaves out.

    The STRIPS relaxed and greedy runs that leave out step t start at t: before it, both run
    every step as the plan does (each step j < t is applicable in the plan's state s_j, which
    the relaxed run's literals include and the greedy run's are), so there the relaxed run
    holds s_0 and the effects of steps 0..t-1, and the greedy run holds s_t. Neither could
    have stopped before t: no goal literal is missing that no step makes (the plan reaches
    the goal), and the stop on what the plan needs looks only past the step left out. (ADL
    runs start at 0: a conditional effect may fire in the relaxed run where it did not in
    the plan.)
    """
    open_steps: list[int] = []
    paths = decisions.paths
    necessary = _necessary_steps(lits, deadline) if shortcuts else set()
    relaxed = state = bits_of(lits.init)  # before step `first`: the two runs from s_0
    first = 0
    for t in range(lits.n):
        if t and not lits.adl:
            relaxed |= lits.eff_bits[t - 1]
            state = lits.plan_bits[t]  # s_t
            first = t
        # what is settled without work is settled even after the deadline
        if t in necessary:
            paths["necessity"] += 1
            continue
        if shortcuts and droppable.get(t):
            decisions.superfluous_steps.add(t)  # the question the demanders' tests settled
        elif deadline.passed():
            decisions.undecided_steps.add(t)
        elif not shortcuts:
            open_steps.append(t)
        elif not lits.reaches_goal(lits.relaxed_final(relaxed, first, skip=t)):
            paths["relaxed"] += 1
        elif lits.greedy_reaches(state, first, skip=t):
            paths["greedy"] += 1
            decisions.superfluous_steps.add(t)
        else:
            open_steps.append(t)
    answers = solver.omittable(instance, open_steps, deadline)
    paths["search"] += len(answers)
    for t in open_steps:
        if t not in answers:
            decisions.undecided_steps.add(t)
        elif answers[t]:
            decisions.superfluous_steps.add(t)

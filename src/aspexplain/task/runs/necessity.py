"""Necessity: steps that are in every valid subsequence of a plan, so never superfluous.

A step is in every valid subsequence if it is the only step that can give a literal to a
consumer that is itself in every valid subsequence (the goal, or such a step): the only
achiever before the consumer, or after the last necessary step that makes the literal false.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right, insort
from collections.abc import Callable
from typing import Protocol

from aspexplain.task.model import Atom


class _Strips(Protocol):
    """What the fixpoint reads of the STRIPS runs (strips.StripsRuns)."""

    atoms: list[Atom]
    n: int
    init: set[int]
    pre: list[tuple[int, ...]]
    eff: list[tuple[int, ...]]
    goal: tuple[int, ...]
    goal_set: frozenset[int]
    achievers: list[list[int]]
    consumers: list[list[int]]


def necessary_steps(lits: _Strips, passed: Callable[[], bool]) -> set[int]:
    """Steps in every valid subsequence of the plan (see Necessity above), as a fixpoint.

    The queue holds (consumer, literal) pairs. For each literal, its achievers and its
    necessary achievers are sorted lists, so that the last necessary step before a consumer
    that makes the literal false, and the achievers after it, are two bisections. When a step
    becomes necessary, only the readers between it and the next necessary step with the same
    effect see a new "last step that makes it false", so only they are asked again. Every
    step added is necessary whatever is added later, so a deadline may stop the fixpoint
    early (when `passed()` says so) and leave a smaller, still sound, set.

    For STRIPS tasks (strips.StripsRuns.necessary_steps), and for ADL ones as adl._Necessity
    reads them: `pre` what a step surely needs, `eff` what it surely makes, `achievers` every
    step that may make a literal.
    """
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
        if polls % 1024 == 0 and passed():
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

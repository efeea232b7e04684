"""Sound shortcuts for the demander question, from which later conditions mention a fact.

Let e hold before step T and let consumed(T) be the preconditions of the steps after T and the
goal facts. Comparing a run of later steps from s_T with one from s_T with e negated:
- if neither e nor its negation is in consumed(T), both runs pass the same conditions, so e
  demands T exactly when the later steps reach the goal from s_T itself (T is droppable);
- if only the negation is missing from consumed(T), every run that works with e negated also
  works without the negation, so e can demand T only if T is droppable.
The ASP search decides every candidate these rules leave open.
"""

from __future__ import annotations

from aspexplain.task import Fact, Task


def consumed_after(task: Task) -> list[frozenset[Fact]]:
    """consumed_after(task)[T]: preconditions of steps T+1.. and the goal facts."""
    result: list[frozenset[Fact]] = [frozenset()] * len(task.steps)
    later = set(task.goal)
    for step in reversed(task.steps):
        result[step.index] = frozenset(later)
        later.update(step.precondition)
    return result


def needs_search(fact: Fact, consumed: frozenset[Fact]) -> bool:
    """Whether negating `fact` can matter beyond what droppability alone decides."""
    return fact.negated() in consumed


def follows_droppable(fact: Fact, consumed: frozenset[Fact]) -> bool:
    """Whether `fact` demands its step exactly when the step is droppable."""
    return fact not in consumed and fact.negated() not in consumed

"""Chains of E-links: which goal facts each step serves.

Step A *serves* goal fact g when a chain of E-links leads from A to (g, Goal): A enables B,
B enables C, ..., and the last step (or A itself) results in g, which fulfills the goal.
Only E-links count, never causal links or D-links: a D-link says that a fact made a step
necessary, not that the producer meant to bring the consumer about, so following it would
bring back the false transitive inferences of causal links (the paper, Sect. IV-D).
"""

from __future__ import annotations

from aspexplain.explanation import GOAL, Explanation


def goal_facts_served(explanation: Explanation) -> dict[int, frozenset[str]]:
    """For every step of the plan, the goal facts it serves (empty when none).

    Every E-link goes forward in the plan, so one backward sweep over consumers settles each
    step after all the steps it enables.
    """
    served: dict[int, set[str]] = {step: set() for step in range(len(explanation.plan))}
    by_consumer: dict[int, list[tuple[str, tuple[int, ...]]]] = {}
    for group in explanation.link_groups:
        if group.kind != "E":
            continue
        if group.consumer == GOAL:
            for step in group.steps:
                served[step].add(group.fact)
        else:
            by_consumer.setdefault(int(group.consumer), []).append((group.fact, tuple(group.steps)))
    for consumer in sorted(by_consumer, reverse=True):
        goals = served[consumer]
        if not goals:
            continue
        for _fact, steps in by_consumer[consumer]:
            for step in steps:
                served[step] |= goals
    return {step: frozenset(goals) for step, goals in served.items()}

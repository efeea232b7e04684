"""The plan's own run beyond STRIPS, as facts for asp/link_windows.lp: the conditional
effects that fire (fired/2) and the facts the formulas and fired conditions use (uses/2),
exactly as asp/plan_uses.lp shows them (design-adl.md sections 2 and 3).

The front-end computes them here, from the run task.py already defines; asp/plan_uses.lp
stays the plain-ASP way to the same facts for the clingo command line, and a test holds the
two equal. Grounding the formulas a second time only for this one deterministic run cost
more than the rest of the links' program.
"""

from __future__ import annotations

from collections.abc import Iterable

from aspexplain.solve.instance import fact_term
from aspexplain.task.model import Atom, Fact, Formula, Task


def _support(formulas: Iterable[Formula], state: frozenset[Atom]) -> list[Fact]:
    used: list[Fact] = []
    for formula in formulas:
        if isinstance(formula, Fact):
            used.append(formula)
        else:
            used += formula.support(state)
    return used


def plan_uses(task: Task) -> tuple[set[tuple[int, int]], set[tuple[Fact, int]]]:
    """fired: (effect number, step); uses: (fact, consumer; len(plan) is the goal). As
    asp/lib/support.lp, a step's plain precondition facts are not among its uses (pre/2
    has them), only what its formulas and its fired conditions use."""
    fired: set[tuple[int, int]] = set()
    uses: set[tuple[Fact, int]] = set()
    state = task.init
    for step in task.steps:
        t = step.index
        uses.update((f, t) for f in _support(step.formulas, state))
        for e, effect in enumerate(step.conditional):
            if effect.fires_in(state):
                fired.add((e, t))
                uses.update((f, t) for f in _support(effect.condition, state))
        state = step.apply(state)
    uses.update((f, len(task.steps)) for f in _support(task.goal_formulas, state))
    return fired, uses


def plan_uses_facts(task: Task) -> str:
    """plan_uses() as ASP facts, one a line, sorted; nothing for a STRIPS task."""
    if not task.adl:
        return ""
    return uses_facts(*plan_uses(task))


def uses_facts(fired: set[tuple[int, int]], uses: set[tuple[Fact, int]]) -> str:
    """What plan_uses gives, as ASP facts, one a line, sorted."""
    lines = [f"fired({e},{t})." for e, t in fired]
    lines += [f"uses({fact_term(f)},{t})." for f, t in uses]
    return "".join(line + "\n" for line in sorted(lines))


def temporal_support_facts(task: Task) -> str:
    """A temporal plan's support/2 for asp/temporal_links.lp: what the formulas of each snap
    condition, invariant (at its read point) and the goal use in the plan's run (design-adl.md
    3 over the happenings); nothing when no condition has a formula."""
    from aspexplain.task.timeline import Timeline

    timeline = Timeline(task)
    states = timeline.states
    lines: set[str] = set()
    for k, h in enumerate(timeline.happenings):
        snap = timeline.snap(k)
        lines.update(f"support({fact_term(f)},c({h.step},{h.snap}))."
                     for f in _support(snap.formulas, states[k]))
    for i, (a, _) in timeline.interval.items():
        invariant = task.steps[i].invariant
        if invariant is not None:
            lines.update(f"support({fact_term(f)},c({i},all))."
                         for f in _support(invariant.formulas, states[a]))
    lines.update(f"support({fact_term(f)},goal)."
                 for f in _support(task.goal_formulas, states[-1]))
    return "".join(f"{line}\n" for line in sorted(lines))

"""Property: on random small temporal plans, the ASP gives exactly what the brute-force
reference gives (design-temporal.md section 4).

Random problems have durative actions with at-start, over-all and at-end conditions (some of
them disjunctions) and effects at start and at end, beside instantaneous actions; steps that
overlap, start at the same time, or start when another ends; actions repeated (two instances
of one action may overlap), so that steps are superfluous; and goals that the negation of a
fact can reach without the step (demanders that are no condition). The effects come first;
the conditions are then drawn from what holds where each snap reads (and what no snap at the
same time writes), so every plan is valid, and every snap that an invariant or a condition
reads can be taken away by a counterfactual. Each property test reports how many of its cases
took each path (decisions.PATHS) and fails if one it must reach was not taken.
"""

from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal

from hypothesis import assume
from hypothesis import strategies as st

from aspexplain.api import explain_task
from aspexplain.decide.decided import Decisions
from aspexplain.explanation import Explanation
from aspexplain.task.model import Task
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from conftest import DATA, REPO, PathsTaken
from reference import assert_agrees_temporal

ATOMS = ("(p0)", "(p1)", "(p2)", "(p3)")


@dataclass(frozen=True)
class RandomPlan:
    domain: str
    problem: str
    plan: str


@dataclass
class _Action:
    duration: int | None  # None: instantaneous
    effects: dict[str, dict[str, bool]]  # snap ("start", "end") -> atom -> added?
    conditions: dict[str, list[tuple[str, bool]]]  # snap ("start", "all", "end") -> literals
    # one more start condition: (or TRUE OTHER) over two literals
    disjunction: tuple[tuple[str, bool], tuple[str, bool]] | None = None


def _literal(atom: str, positive: bool) -> str:
    return atom if positive else f"(not {atom})"


def _pddl(name: str, action: _Action) -> str:
    def effects(snap: str) -> list[str]:
        return [_literal(a, added) for a, added in sorted(action.effects[snap].items())]

    def conditions(snap: str) -> list[str]:
        return [_literal(a, positive) for a, positive in action.conditions[snap]]

    start = conditions("start")
    if action.disjunction is not None:
        true, other = action.disjunction
        start.append(f"(or {_literal(*other)} {_literal(*true)})")
    if action.duration is None:
        return (f"(:action {name} :parameters () :precondition (and {' '.join(start)})"
                f" :effect (and {' '.join(effects('start'))}))")
    timed = ([f"(at start {c})" for c in start]
             + [f"(over all {c})" for c in conditions("all")]
             + [f"(at end {c})" for c in conditions("end")])
    timed_effects = ([f"(at start {e})" for e in effects("start")]
                     + [f"(at end {e})" for e in effects("end")])
    return (f"(:durative-action {name} :parameters () :duration (= ?duration {action.duration})"
            f" :condition (and {' '.join(timed)}) :effect (and {' '.join(timed_effects)}))")


def _effects(draw: st.DrawFn) -> dict[str, bool]:
    found = {}
    for atom in ATOMS:
        kind = draw(st.integers(0, 5))
        if kind <= 1:
            found[atom] = kind == 0
    return found


@st.composite
def temporal_plans(draw: st.DrawFn) -> RandomPlan:
    """A valid temporal plan of up to 6 steps."""
    init = {a for a in ATOMS if draw(st.booleans())}
    actions: list[_Action] = []
    steps: list[tuple[int, int]] = []  # (action, start time)
    time = 0
    for _ in range(draw(st.integers(0, 6))):
        time += draw(st.sampled_from((0, 0, 1, 1, 2, 3)))
        if actions and draw(st.integers(0, 2)) == 0:
            index = draw(st.integers(0, len(actions) - 1))  # an earlier action again
        else:
            duration = draw(st.sampled_from((None, 1, 2, 2, 3, 4)))
            actions.append(_Action(duration, {"start": _effects(draw), "end": _effects(draw)
                                              if duration is not None else {}},
                                   {"start": [], "all": [], "end": []}))
            index = len(actions) - 1
        steps.append((index, time))
    # the happenings: (time, ends first, step, snap), and the states s_0..s_m
    snaps = []
    for i, (index, start) in enumerate(steps):
        duration = actions[index].duration
        snaps.append((start, 1, i, "start"))
        if duration is not None:
            snaps.append((start + duration, 0, i, "end"))
    snaps.sort()
    states = [set(init)]
    for _, _, i, snap in snaps:
        state = set(states[-1])
        for atom, added in actions[steps[i][0]].effects[snap].items():
            if not added:
                state.discard(atom)
        state |= {a for a, added in actions[steps[i][0]].effects[snap].items() if added}
        states.append(state)
    # snaps at one time must not interfere: no add of one where another deletes, and no
    # condition on what another writes (kept out of the conditions below)
    written_at: dict[int, list[tuple[int, dict[str, bool]]]] = {}
    for t, _, i, snap in snaps:
        written_at.setdefault(t, []).append((i, actions[steps[i][0]].effects[snap]))
    for together in written_at.values():
        for i, one in together:
            for j, other in together:
                assume(i == j or not any(one.get(a) is True and other.get(a) is False
                                         for a in ATOMS))
    # what each snap of each step reads, to draw the conditions from
    holds: dict[tuple[int, str], set[tuple[str, bool]]] = {}
    for k, (t, _, i, snap) in enumerate(snaps):
        busy = {a for j, effects in written_at[t] if j != i for a in effects}
        holds[i, snap] = {(a, a in states[k]) for a in ATOMS if a not in busy}
    for i, (index, start) in enumerate(steps):
        duration = actions[index].duration
        if duration is None:
            continue
        a = max(k for k, s in enumerate(snaps) if s[0] == start) + 1
        b = min(k for k, s in enumerate(snaps) if s[0] == start + duration)
        holds[i, "all"] = {(x, x in states[a]) for x in ATOMS
                           if all((x in states[p]) == (x in states[a]) for p in range(a, b + 1))}
    for index, action in enumerate(actions):
        instances = [i for i, (j, _) in enumerate(steps) if j == index]
        for snap in ("start", "all", "end") if action.duration is not None else ("start",):
            common = set.intersection(*(holds[i, snap] for i in instances))
            action.conditions[snap] = sorted(draw(st.sets(st.sampled_from(sorted(common)),
                                                          max_size=3))) if common else []
        common = set.intersection(*(holds[i, "start"] for i in instances))
        if common and draw(st.integers(0, 3)) == 0:  # (or TRUE OTHER), OTHER maybe false
            true = draw(st.sampled_from(sorted(common)))
            other = (draw(st.sampled_from(sorted({x for x, _ in common}))), draw(st.booleans()))
            action.disjunction = (true, other)
    final = states[-1]
    goal = draw(st.sets(st.sampled_from(ATOMS), max_size=3)) if draw(st.integers(0, 3)) else []
    goal_text = " ".join(_literal(a, a in final) for a in sorted(goal))
    domain = ("(define (domain random-time) (:requirements :durative-actions "
              ":negative-preconditions :disjunctive-preconditions)"
              f" (:predicates {' '.join(ATOMS)}) "
              + " ".join(_pddl(f"act{i}", a) for i, a in enumerate(actions)) + ")")
    problem = (f"(define (problem random-time-p) (:domain random-time) "
               f"(:init {' '.join(sorted(init))}) (:goal (and {goal_text})))")
    lines = []
    for index, start in steps:
        duration = actions[index].duration
        written = f"{Decimal(start):.3f}: (act{index})"
        lines.append(written if duration is None else f"{written} [{duration}.000]")
    return RandomPlan(domain, problem, "\n".join(lines) + "\n")


def _explained(example: RandomPlan, decisions: Decisions,
               shortcuts: bool = True) -> tuple[Explanation, Task]:
    loaded = load(example.domain, example.problem, example.plan)
    validate(loaded.task, loaded.plan_name)
    return explain_task(loaded.task, shortcuts, decisions=decisions), loaded.task


DOOR = RandomPlan(*((REPO / "examples" / "door-temporal" / name).read_text()
                    for name in ("domain.pddl", "problem.pddl", "plan")))
# a plan whose search finds a witness that settles another question of its step
REUSE = RandomPlan(*((DATA / "temporal-witness-reuse" / name).read_text()
                     for name in ("domain.pddl", "problem.pddl", "plan")))


def test_asp_equals_brute_force_on_temporal_plans(paths_taken: PathsTaken) -> None:
    def body(example: RandomPlan, decisions: Decisions) -> None:
        explanation, task = _explained(example, decisions)
        assert_agrees_temporal(explanation, task)

    paths_taken.check(temporal_plans(), body, 250, DOOR, REUSE)
    paths_taken.require("relevance", "relaxed", "greedy", "necessity", "reuse", "search")


def test_plain_search_equals_shortcuts_on_temporal_plans(paths_taken: PathsTaken) -> None:
    def body(example: RandomPlan, decisions: Decisions) -> None:
        loaded = load(example.domain, example.problem, example.plan)
        plain = explain_task(loaded.task, shortcuts=False)
        assert plain == explain_task(loaded.task, decisions=decisions)

    paths_taken.check(temporal_plans(), body, 100, DOOR, REUSE)
    paths_taken.require("relaxed", "greedy", "reuse", "search")


def test_a_temporal_plan_whose_witnesses_are_reused_agrees_with_brute_force() -> None:
    decisions = Decisions()
    explanation, task = _explained(REUSE, decisions)
    assert decisions.paths["reuse"]
    assert_agrees_temporal(explanation, task)

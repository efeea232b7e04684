"""The early exits of the relaxed and greedy runs (literals.py) never change their answer.

Both runs look every 16 steps whether they can stop: no when a goal literal is missing that
no step left makes, yes when they hold what the plan's steps left read of its state
(`StripsRuns.needed`). The plans of test_differential are too short to reach a sixteenth step,
so here plans run to 48 steps and repeat earlier actions, so that a run that left the plan
can fall back in step with it. Each exit is compared with the whole run, from random starts
(any set of literals for the relaxed run, a state for the greedy one), at every first step,
with and without a step skipped. The relaxed and greedy runs from s_t are made only as far as
they are asked (StripsRuns.relaxed_without, GreedyTrace), and the goal literals the relaxed run
misses are found from it (StripsStep._missing): these are compared with the whole runs too.
"""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aspexplain.task.runs.strips import StripsRuns, StripsStep
from aspexplain.task.runs.traces import GreedyTrace
from aspexplain.task.sources import load
from test_differential import ATOMS, RandomPlan, _pddl_literal, random_plans


@st.composite
def long_plans(draw: st.DrawFn) -> RandomPlan:
    """A valid plan of 17 to 48 steps over a few atoms; most steps repeat an action already
    in the plan that applies in the state reached."""
    atoms = draw(st.lists(st.sampled_from(ATOMS), min_size=2, max_size=5, unique=True))
    state = {a for a in atoms if draw(st.booleans())}
    init = sorted(state)
    actions: list[tuple[list[tuple[str, bool]], list[str], list[str]]] = []
    plan = []
    for _ in range(draw(st.integers(min_value=17, max_value=48))):
        usable = [i for i, (pre, _, _) in enumerate(actions)
                  if all((a in state) == value for a, value in pre)]
        if usable and draw(st.integers(0, 3)):
            index = draw(st.sampled_from(usable))
        else:
            pre = [(a, a in state) for a in atoms if draw(st.integers(0, 2)) == 0]
            add = [a for a in atoms if draw(st.integers(0, 2)) == 0]
            delete = [a for a in atoms if draw(st.integers(0, 2)) == 0]
            actions.append((pre, add, delete))
            index = len(actions) - 1
        _, add, delete = actions[index]
        state = (state - set(delete)) | set(add)
        plan.append(f"(act{index})")
    goal = [(a, a in state) for a in atoms if draw(st.booleans())]
    written = [
        f"(:action act{i} :parameters ()"
        f" :precondition (and {' '.join(_pddl_literal(a, v) for a, v in pre)})"
        f" :effect (and {' '.join([*add, *(f'(not {a})' for a in delete)])}))"
        for i, (pre, add, delete) in enumerate(actions)]
    domain = (
        "(define (domain random) (:requirements :strips :negative-preconditions)"
        " (:constants a b) (:predicates (p ?x) (q) (r ?x ?y)) " + " ".join(written) + ")")
    problem = (
        f"(define (problem random-p) (:domain random) (:init {' '.join(init)})"
        f" (:goal (and {' '.join(_pddl_literal(a, v) for a, v in goal)})))")
    return RandomPlan(domain, problem, ";".join(plan))


def _whole_relaxed(lits: StripsRuns, start: int, first: int, skip: int) -> int:
    literals = start
    for j in range(first, lits.n):
        if j != skip and lits.pre_bits[j] & literals == lits.pre_bits[j]:
            literals |= lits.eff_bits[j]
    return literals


def _whole_greedy(lits: StripsRuns, start: int, first: int, skip: int) -> int:
    literals = start
    for j in range(first, lits.n):
        if j != skip and lits.pre_bits[j] & literals == lits.pre_bits[j]:
            literals = (literals & lits.keep_bits[j]) | lits.eff_bits[j]
    return literals


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(long_plans(), st.data())
def test_early_exits_answer_as_the_whole_runs(example: RandomPlan, data: st.DataObject) -> None:
    lits = StripsRuns(load(example.domain, example.problem, example.plan).task)
    atoms = len(lits.atoms)
    states = [bits for _, _, bits in lits.states_backwards()][::-1]
    for _ in range(4):
        # a state of the plan with some atoms flipped, or any set of literals
        t = data.draw(st.integers(0, lits.n - 1))
        flips = data.draw(st.lists(st.integers(0, atoms - 1), max_size=2))
        state = states[t]
        for atom in flips:
            state ^= 0b11 << 2 * atom
        anything = data.draw(st.integers(0, (1 << 2 * atoms) - 1))
        # a skipped step where the runs look whether to stop is where an exit could go wrong
        skip = data.draw(st.one_of(st.sampled_from([-1, *range(16, lits.n, 16)]),
                                   st.integers(0, lits.n - 1)))
        for first in range(lits.n + 1):
            for start in (state, anything):
                whole = _whole_relaxed(lits, start, first, skip)
                assert (lits.reaches_goal(lits.relaxed_final(start, first, skip))
                        == lits.reaches_goal(whole))
            whole = _whole_greedy(lits, state, first, skip)
            assert lits.greedy_reaches(state, first, skip) == lits.reaches_goal(whole)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(long_plans(), random_plans()), st.sampled_from([0, 1, 2, 64]), st.data())
def test_runs_made_as_far_as_asked_are_the_whole_runs(example: RandomPlan, looked_at: int,
                                                      data: st.DataObject) -> None:
    lits = StripsRuns(load(example.domain, example.problem, example.plan).task)

    class Step(StripsStep):
        LOOKED_AT = looked_at  # how many goal literals it looks at before it makes the rest

    for t, _, bits in lits.states_backwards():
        held = [bits]  # before each step after t, and after the last
        for pre, eff in zip(lits.pre_bits[t + 1:], lits.eff_bits[t + 1:], strict=True):
            held.append(held[-1] | eff if pre & held[-1] == pre else held[-1])
        assert (Step(lits, bits, t).missing
                == lits.earliest_missing(lits.goal_bits & ~held[-1]))
        trace = lits.relaxed_without(t, bits)
        for j in data.draw(st.permutations(range(t + 1, lits.n + 1))):
            assert trace.before(j) == held[j - t - 1]
        greedy, ran = [bits], []
        for j in range(t + 1, lits.n):
            literals = greedy[-1]
            if lits.pre_bits[j] & literals == lits.pre_bits[j]:
                ran.append(j)
                literals = (literals & lits.keep_bits[j]) | lits.eff_bits[j]
            greedy.append(literals)
        trace = GreedyTrace(lits, bits, t + 1)
        for j in data.draw(st.permutations(range(t + 1, lits.n + 1))):
            assert trace.before(j) == greedy[j - t - 1]
            assert j == lits.n or trace.ran(j) == (j in ran)
        assert trace.steps == ran


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(long_plans(), st.data())
def test_greedy_runs_made_together_are_each_the_whole_run(example: RandomPlan,
                                                          data: st.DataObject) -> None:
    # StripsRuns.greedy_over runs from many starts at once, a mask of runs per literal; each
    # must answer as the greedy run over the same steps, alone and to the end
    lits = StripsRuns(load(example.domain, example.problem, example.plan).task)
    atoms = len(lits.atoms)
    states = [bits for _, _, bits in lits.states_backwards()][::-1]
    for _ in range(3):
        steps = sorted(data.draw(st.lists(st.integers(0, lits.n - 1), unique=True)))
        run = lits.greedy_over(steps)
        base = states[data.draw(st.integers(0, lits.n - 1))]
        flips = [sum(0b11 << 2 * atom for atom in flipped) for flipped in data.draw(
            st.lists(st.lists(st.integers(0, atoms - 1), max_size=2, unique=True),
                     max_size=70))]
        for first in range(len(steps) + 1):
            reached = run(base, flips, first)
            for q, flip in enumerate(flips):
                literals = base ^ flip
                for j in steps[first:]:
                    if lits.pre_bits[j] & literals == lits.pre_bits[j]:
                        literals = (literals & lits.keep_bits[j]) | lits.eff_bits[j]
                assert bool(reached >> q & 1) == lits.reaches_goal(literals)
            assert reached >> len(flips) == 0

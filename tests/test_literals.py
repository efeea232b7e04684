"""The runs of literals.py against plain loops over the steps, on long random valid plans
(long enough that made_between uses its blocks)."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from aspexplain.task.model import Atom, Fact, Step, Task
from aspexplain.task.runs.strips import StripsRuns

ATOMS = tuple(Atom("p", (str(i),)) for i in range(6))


@st.composite
def long_tasks(draw: st.DrawFn) -> Task:
    """A valid plan of up to 400 steps over six atoms: preconditions are drawn from the state
    the plan is in, so that every step is applicable; effects are rare, so that facts stay
    unmade (and steps unfired in the relaxed runs) for long stretches.

    The steps' parts come from a Random that hypothesis seeds (st.randoms): thousands of
    draws a plan, each through hypothesis's own choices, made three quarters of this file's
    time, for plans of the same kind."""
    random = draw(st.randoms(use_true_random=True))
    state = {a for a in ATOMS if draw(st.booleans())}
    init = frozenset(state)
    steps = []
    for index in range(draw(st.integers(min_value=1, max_value=400))):
        pre = tuple(Fact(a, a in state) for a in ATOMS if random.randint(0, 3) == 0)
        add = tuple(a for a in ATOMS if random.randint(0, 9) == 0)
        delete = tuple(a for a in ATOMS if a not in add and random.randint(0, 9) == 0)
        state = (state - set(delete)) | set(add)
        steps.append(Step(index, f"act{index}", (), pre, add, delete))
    goal = tuple(Fact(a, a in state) for a in ATOMS if draw(st.booleans()))
    return Task.build(init, goal, steps)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(long_tasks(), st.data())
def test_the_relaxed_run_without_a_step_is_the_plain_one(task: Task, data: st.DataObject
                                                         ) -> None:
    lits = StripsRuns(task)
    n = lits.n
    for t, _, bits in lits.states_backwards():
        if t % 7 and t != n - 1:
            continue  # every seventh step, and the last: the plain loops are quadratic
        run = lits.relaxed_without(t, bits)
        literals = bits
        for j in range(t + 1, n):
            pre = lits.pre_bits[j]
            assert run.before(j) == literals
            assert run.fired(j) == (pre & literals == pre)
            if pre & literals == pre:
                literals |= lits.eff_bits[j]
        assert run.before(n) == literals
    for _ in range(20):
        first = data.draw(st.integers(0, n))
        stop = data.draw(st.integers(first, n))
        made = 0
        for eff in lits.eff_bits[first:stop]:
            made |= eff
        assert lits.made_between(first, stop) == made

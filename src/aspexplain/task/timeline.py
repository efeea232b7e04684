"""A temporal plan's happenings, their order and the plan's run (design-temporal.md 2-3).

Step i (the i-th line of the plan) starts at τ_i and, if durative, ends at τ_i + d_i: two
*snaps*, its start and its end; an instantaneous step is one snap ("at"). The snaps ordered by
time, ends before starts at equal times, then by step number, are the happening sequence
h_0 .. h_{m-1}; s_k is the state h_k reads (s_0 the initial state, s_m the final one). The
invariant (over all) of a durative step holds in the states from the one after the last snap
at τ_i through the one before the first snap at τ_i + d_i: `interval`, its first state the
read point for links.

`validate_temporal` checks a plan as VAL does (`Validate -t EPSILON`), with messages that name
the step, its times, the snap and each unsatisfied fact.
"""

from __future__ import annotations

from decimal import Decimal
from functools import cached_property
from typing import Literal, NamedTuple

from aspexplain.errors import InvalidPlanError, Location
from aspexplain.task.model import Atom, Fact, Snap, Step, Task, why_false

SnapKind = Literal["start", "end", "at"]
EPSILON = Decimal("0.001")  # VAL's -t 0.001, the separation POPF and OPTIC print


def shown_time(value: Decimal) -> str:
    """A time or a duration as a person writes it: 7.01, 2, 0.5 (no exponent, no 0s)."""
    text = format(value.normalize(), "f")
    return "0" if text in ("-0", "") else text


class Happening(NamedTuple):
    step: int
    snap: SnapKind
    time: Decimal


def snap_of(step: Step, kind: SnapKind) -> Snap:
    """The conditions and effects of one snap of a step."""
    if kind == "end":
        assert step.end is not None
        return step.end
    return step.start


def snap_name(kind: SnapKind) -> str:
    return {"start": "at start", "end": "at end", "at": "precondition"}[kind]


class Timeline:
    """The happenings of a temporal task, where each step's snaps stand among them, and the
    plan's run over them."""

    def __init__(self, task: Task) -> None:
        self.task = task
        # a happening's `step` is the step's place in task.steps (its number, but in a plan
        # with a step left out, as `why` validates one)
        happenings: list[Happening] = []
        for i, step in enumerate(task.steps):
            assert step.time is not None
            if step.end is None:
                happenings.append(Happening(i, "at", step.time))
            else:
                happenings.append(Happening(i, "start", step.time))
                happenings.append(Happening(i, "end", step.time + (step.duration or 0)))
        happenings.sort(key=lambda h: (h.time, h.snap != "end", h.step))
        self.happenings = tuple(happenings)
        self.m = len(happenings)
        self.start_at = [0] * len(task.steps)  # h_k of each step's start (its only snap)
        self.end_at = [0] * len(task.steps)  # h_k of each step's end (its start: instantaneous)
        for k, h in enumerate(happenings):
            if h.snap == "end":
                self.end_at[h.step] = k
            else:
                self.start_at[h.step] = k
                self.end_at[h.step] = k
        # per durative step: the states s_a .. s_b its invariant must hold in
        self.interval: dict[int, tuple[int, int]] = {}
        times = [h.time for h in happenings]
        for i, step in enumerate(task.steps):
            if step.end is not None:
                a = self.start_at[i] + 1
                while a < self.m and times[a] == times[self.start_at[i]]:
                    a += 1
                b = self.end_at[i]
                while b > 0 and times[b - 1] == times[self.end_at[i]]:
                    b -= 1
                self.interval[i] = (a, max(a, b))

    def snap(self, k: int) -> Snap:
        h = self.happenings[k]
        return snap_of(self.task.steps[h.step], h.snap)

    def running_at(self, k: int) -> list[int]:
        """The steps started before h_k and ending after it: their ends cannot be undone."""
        return [i for i, step in enumerate(self.task.steps)
                if step.end is not None and self.start_at[i] < k < self.end_at[i]]

    @cached_property
    def states(self) -> list[frozenset[Atom]]:
        """s_0 .. s_m of the plan's run, every snap applied, valid or not."""
        states = [self.task.init]
        for k in range(self.m):
            snap = self.snap(k)
            states.append((states[-1] - frozenset(snap.delete)) | frozenset(snap.add))
        return states

    def read_point(self, i: int) -> int:
        """The state a durative step's invariant is read in for links: its interval's first."""
        return self.interval[i][0]


def unsatisfied(snap: Snap, state: frozenset[Atom]) -> list[str]:
    failed = list(snap.failed_equalities)
    failed += [str(f) for f in snap.precondition if not f.holds_in(state)]
    failed += [text for f in snap.formulas for text in why_false(f, state)]
    return failed


def reads(snap: Snap) -> set[Atom]:
    """The atoms a snap's condition reads."""
    return {f.atom for f in snap.literals()}


def writes(snap: Snap) -> set[Atom]:
    return {*snap.add, *snap.delete}


def interference(one: Snap, other: Snap) -> Atom | None:
    """An atom through which two snaps interfere (design-temporal.md 2): one writes what the
    other's condition reads, or one adds what the other deletes."""
    for a, b in ((one, other), (other, one)):
        clash = writes(a) & reads(b)
        if clash:
            return min(clash)
        clash = set(a.add) & set(b.delete)
        if clash:
            return min(clash)
    return None


def describe_step(step: Step) -> str:
    """`step 1 (move office lab) [2.01-7.01]`, `step 3 (press) at 4`."""
    assert step.time is not None
    if step.end is None:
        return f"step {step.index} {step} at {shown_time(step.time)}"
    assert step.duration is not None
    return (f"step {step.index} {step} [{shown_time(step.time)}\N{EN DASH}"
            f"{shown_time(step.time + step.duration)}]")


def _snap_phrase(h: Happening, task: Task) -> str:
    step = task.steps[h.step]
    if h.snap == "at":
        return f"step {step.index} {step}"
    return f"the {h.snap} of step {step.index} {step}"


def validate_temporal(task: Task, plan_file: str, epsilon: Decimal = EPSILON) -> frozenset[Atom]:
    """The final state of a valid temporal plan, or an `InvalidPlanError` naming the first
    failure in the happening sequence."""
    timeline = Timeline(task)
    happenings = timeline.happenings
    # interfering snaps closer than epsilon (equal times included, and only those for 0)
    for x in range(timeline.m):
        for y in range(x + 1, timeline.m):
            gap = happenings[y].time - happenings[x].time
            if gap > epsilon or (gap == epsilon and epsilon > 0) or (epsilon == 0 and gap > 0):
                break
            if happenings[x].step == happenings[y].step:
                continue
            atom = interference(timeline.snap(x), timeline.snap(y))
            if atom is not None:
                first, second = happenings[x], happenings[y]
                step = task.steps[second.step]
                apart = ("at the same time" if gap == 0
                         else f"{shown_time(gap)} apart")
                raise InvalidPlanError(
                    f"{_snap_phrase(first, task)} at {shown_time(first.time)} and "
                    f"{_snap_phrase(second, task)} at {shown_time(second.time)} interfere on "
                    f"{atom}, {apart}: PDDL 2.1 needs interfering snaps at least "
                    f"{shown_time(epsilon)} apart (--epsilon)",
                    Location(plan_file, step.line))
    states = timeline.states
    for k in range(timeline.m + 1):
        state = states[k]
        for i, (a, b) in timeline.interval.items():
            if a <= k <= b:
                step = task.steps[i]
                assert step.invariant is not None
                failed = unsatisfied(step.invariant, state)
                if failed:
                    raise InvalidPlanError(
                        f"{describe_step(step)}: over all {', '.join(failed)} fails "
                        f"{_broken_by(timeline, step.invariant, k, a)}",
                        Location(plan_file, step.line))
        if k == timeline.m:
            break
        h = happenings[k]
        step = task.steps[h.step]
        failed = unsatisfied(timeline.snap(k), state)
        if failed:
            said = (f"{describe_step(step)} is not applicable" if h.snap == "at" else
                    f"{describe_step(step)}: its {snap_name(h.snap)} condition fails at "
                    f"{shown_time(h.time)}")
            raise InvalidPlanError(f"{said}: unsatisfied {', '.join(failed)}",
                                   Location(plan_file, step.line))
    final = states[timeline.m]
    unmet = [str(f) for f in task.goal if not f.holds_in(final)]
    unmet += [text for f in task.goal_formulas for text in why_false(f, final)]
    if unmet:
        raise InvalidPlanError(
            f"the goal is not reached after {len(task.steps)} step(s): unmet " + ", ".join(unmet),
            Location(plan_file))
    return final


def _broken_by(timeline: Timeline, invariant: Snap, k: int, a: int) -> str:
    """`at 4.5, after the end of step 2 (close-door)`: the latest snap before s_k that made a
    failing fact false, or that it was false from the start."""
    task = timeline.task
    state = timeline.states[k]
    failing = {f.atom for f in invariant.literals() if not f.holds_in(state)}
    for j in range(k - 1, -1, -1):
        snap = timeline.snap(j)
        if writes(snap) & failing:
            h = timeline.happenings[j]
            when = shown_time(h.time)
            if j < a - 1:
                when = shown_time(timeline.happenings[a - 1].time)
                return f"at {when}, as {_snap_phrase(h, task)} left it"
            return f"at {when}, after {_snap_phrase(h, task)}"
    when = shown_time(timeline.happenings[a - 1].time) if a > 0 else "0"
    return f"at {when}: it is false initially"


def producers_of(timeline: Timeline, fact: Fact, before: int) -> tuple[bool, list[int]]:
    """PRODUCER (design-temporal.md 4) of `fact` for a consumer reading s_before: whether Init
    is one, and the happenings h_j (j < before) whose effects make it, with no happening
    strictly between that makes it false."""
    producers: list[int] = []
    for j in range(before - 1, -1, -1):
        snap = timeline.snap(j)
        made = set(snap.effects())
        if fact in made:
            producers.append(j)
        elif fact.negated() in made:
            return False, producers[::-1]
    return fact.holds_in(timeline.task.init), producers[::-1]

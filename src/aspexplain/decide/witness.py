"""A witness for every demander: the later steps that would have reached the goal without it.

DEMANDER(e, t) says that some subsequence W of steps t+1..n-1, run from s_t with e negated, is
applicable and reaches the goal. W is the witness, and it answers "what would have happened
otherwise". It comes from whichever test decided the question (src/aspexplain/decisions.py):

- The greedy run (run the later steps in order, skip any that is not applicable). Whenever it
  reaches the goal with e negated, its steps are the witness. That covers every question the
  greedy shortcut or the relevance test decided: relevance ties e to a droppable step, where
  the run never reads e's atom, so the greedy run with e negated is the one from s_t.
- Otherwise the ASP search decided it, and one answer set of the same search
  (asp/witness.lp, under the assumption negate(e, t)) gives the kept steps.

Either run may keep steps that do nothing for the goal (the greedy run keeps every step it
can run). So a witness is pruned, in one backward pass over its run: a step stays only when
it changes an atom that a later step that stays, or the goal, reads before another step that
stays writes it. Dropping any other step leaves every value read by what stays as it was in
the run, so the pruned witness is still applicable and reaches the goal. `shortest=True` asks
the ASP for every witness instead, with the fewest kept steps (asp/shortest_witness.lp, a
#minimize over the steps that run), which needs no pruning.

A task beyond STRIPS (design-adl.md: conditional effects, formulas) has effects that depend
on the state, which the bit runs here do not follow: there the ASP gives every witness, with
the fewest steps, as for `shortest=True`. So it does for a temporal plan (design-temporal.md),
whose witnesses are steps kept whole beside the ends of the steps already running, which
are no part of the witness: they always run.

The greedy runs share their prefix as the decisions do: with e negated the run is the run from
s_t until the first later step that reads e's atom, unless a step it runs before then writes
the atom, after which the two runs are one.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Iterable

from aspexplain.deadline import Deadline
from aspexplain.solve import solver
from aspexplain.solve.instance import Specialised
from aspexplain.task.model import Fact, Task
from aspexplain.task.runs.strips import StripsRuns
from aspexplain.task.runs.traces import GreedyTrace

Witnesses = dict[tuple[Fact, int], tuple[int, ...]]


def witnesses(task: Task, instance: str, demanders: Iterable[tuple[Fact, int]],
              shortest: bool = False, deadline: Deadline | None = None,
              shortcuts: bool = True) -> Witnesses:
    """A witness (steps in plan order) for each demander; one that the deadline left without
    a witness is missing from the result. `shortcuts=False` asks the ASP for every witness,
    the greedy run for none (as explain_task's `shortcuts`)."""
    deadline = deadline or Deadline(None)
    # `adl`, `temporal`: the reader's flags; a temporal witness keeps steps whole, which the
    # STRIPS bit runs here do not follow
    shortest = shortest or getattr(task, "adl", False) or getattr(task, "temporal", False)
    wanted = sorted(set(demanders), key=lambda d: (d[1], d[0]))
    found: Witnesses = {}
    lits = None if shortest else StripsRuns(task)
    starts = {} if lits is None else _starts(lits, {t for _, t in wanted})
    if lits is not None and shortcuts:
        found = _greedy_witnesses(lits, starts, wanted)
    rest = [(fact, t) for fact, t in wanted if (fact, t) not in found]
    for (fact, t), kept in solver.witness_steps(instance, rest, shortest, deadline,
                                                Specialised(task, instance)).items():
        assert fact is not None
        found[fact, t] = kept
    if lits is not None:
        _prune(lits, starts, found)
    if not deadline.passed() and len(found) < len(wanted):
        missing = next(d for d in wanted if d not in found)
        raise RuntimeError(f"no witness for the demander {missing[0]} of step {missing[1]}: "
                           "a bug in aspexplain's decisions or encodings")
    return found


def _prune(lits: StripsRuns, starts: dict[int, int], found: Witnesses) -> None:
    """Prune every witness in place (see the module docstring)."""
    pruner = _Pruner(lits)
    # a fact whose atom nothing after t reads never counts in the pruning: the demanders of
    # one step with such facts and the same run share the pruned witness
    unread: dict[tuple[int, tuple[int, ...]], tuple[int, ...]] = {}
    for (fact, t), kept in found.items():
        literal = lits.literal_of[fact]
        shared = lits.first_reader_after(literal, t) > lits.n
        if shared and (t, kept) in unread:
            found[fact, t] = unread[t, kept]
            continue
        found[fact, t] = pruner.pruned(starts[t] & ~(1 << literal) | 1 << (literal ^ 1), kept)
        if shared:
            unread[t, kept] = found[fact, t]


def _starts(lits: StripsRuns, steps: set[int]) -> dict[int, int]:
    """s_t as bits, for each of the steps t."""
    return {t: bits for t, _, bits in lits.states_backwards() if t in steps}


def _greedy_witnesses(lits: StripsRuns, starts: dict[int, int],
                      wanted: list[tuple[Fact, int]]) -> Witnesses:
    """The witnesses the greedy run gives (those whose greedy run reaches the goal)."""
    by_step: dict[int, list[Fact]] = {}
    for fact, t in wanted:
        by_step.setdefault(t, []).append(fact)
    found: Witnesses = {}
    for t, facts in by_step.items():
        trace = GreedyTrace(lits, starts[t], t + 1)
        for fact in facts:
            kept = _flipped_greedy(lits, t, lits.literal_of[fact], trace)
            if kept is not None:
                found[fact, t] = kept
    return found


def _flipped_greedy(lits: StripsRuns, t: int, fact: int, trace: GreedyTrace
                    ) -> tuple[int, ...] | None:
    """The steps of the greedy run from s_t with literal `fact` negated, if it reaches the
    goal; `trace` is the greedy run from s_t itself."""
    departure = lits.departure(fact, t, trace)
    if departure is None:  # the run writes the atom before reading it: the two runs are one
        return tuple(trace.steps) if lits.reaches_goal(trace.before(lits.n)) else None
    first, literals = departure
    flipped = GreedyTrace(lits, literals, first)
    if not lits.reaches_goal(flipped.before(lits.n)):
        return None
    return tuple(trace.steps[:bisect_left(trace.steps, first)] + flipped.steps)


def _both_literals(literals: int, even: int) -> int:
    """Both literals of every atom one of `literals` belongs to: literal 2i is atom i true,
    2i+1 false, so an atom is a pair of neighbouring bits, and `even` has every bit 2i set."""
    return literals | (literals & even) << 1 | (literals >> 1) & even


class _Pruner:
    """Prunes witnesses (see the module docstring). The atoms whose value must stay are held
    with both their literals, so that one `and` tells whether a step changes one of them."""

    def __init__(self, lits: StripsRuns) -> None:
        even = ((1 << 2 * len(lits.atoms)) - 1) // 3  # binary 0101...01
        self.lits = lits
        self.read = [_both_literals(pre, even) for pre in lits.pre_bits]
        self.goal_read = _both_literals(lits.goal_bits, even)

    def pruned(self, start: int, kept: tuple[int, ...]) -> tuple[int, ...]:
        """The steps of `kept` that change an atom read later: a backward pass over the run
        of `kept` from `start` (bits)."""
        keep, eff, touched, read = (self.lits.keep_bits, self.lits.eff_bits,
                                    self.lits.touched_bits, self.read)
        before = []
        literals = start
        for j in kept:
            before.append(literals)
            literals = (literals & keep[j]) | eff[j]
        needed = self.goal_read
        stays = []
        for j, literals in zip(reversed(kept), reversed(before), strict=True):
            if needed & eff[j] & ~literals:  # j makes true a literal of an atom still read
                stays.append(j)
                needed = needed & ~touched[j] | read[j]
        return tuple(reversed(stays))

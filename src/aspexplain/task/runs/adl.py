"""The runs beyond STRIPS (design-adl.md: formulas and conditional effects), and the sound
tests of one step on them: the Runs and StepTests of runs/protocol.py for an ADL task.

Which tests stay, and why they stay sound:
- Relevance. A fact is read by a later step when a literal of it is in that step's
  precondition formulas, and the atom of every literal in a condition is read either way
  (a condition that reads e can fire or not, which is not monotone in e). Formulas are in
  negation normal form, so a run that reads e only positively is monotone in e, as with
  STRIPS; `pre` and `goal` hold these read literals.
- Refutation. The relaxed run fires a step when its precondition formulas hold over the set
  of literals (a literal holds when it is in the set; and/or are monotone), and adds the
  literals of every conditional effect whose condition holds over the set: any real run of a
  subsequence holds only literals of the set, since a condition that holds in a real state
  holds over any superset of it. The cheaper bound on the last producer is left out.
- Witness. The greedy run applies each applicable step with the effects that fire in its
  own state: a real run, so reaching the goal is a witness.
- Shared runs. A run with one fact negated is followed as its difference from the run from
  s_t (kept before each later step): a step that reads no atom where the two differ (in a
  precondition, formula or condition) is applicable in both or neither, fires the same
  effects, and so only shrinks the difference (the relaxed run: by what it adds; the greedy
  run: by the atoms it writes). Only the steps that read the difference are evaluated, and
  the result is exactly that of the negated run.
- Necessity is switched off: a disjunctive precondition does not need any one literal, and a
  conditional delete may not fire in another subsequence; no step is taken as necessary, and
  each step's superfluousness goes to the relaxed, greedy and ASP tests.
- A step whose droppability the greedy witness shows reads like STRIPS, with the literals a
  step reads (its formulas' literals, its conditions' atoms either way) in place of its
  preconditions.
"""

from __future__ import annotations

from bisect import bisect_left
from collections.abc import Callable, Iterable, Iterator, Sequence
from typing import NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.task.model import Fact, Formula, Junction, Step, Task
from aspexplain.task.runs.formulas import SECONDS_PER_COMPILED_PART, Node, Tree, compile_tree
from aspexplain.task.runs.numbering import Numbered, bits_of
from aspexplain.task.runs.protocol import by_the_runs


class _Effect(NamedTuple):
    """A conditional effect: its condition (a literal mask and nodes), what it sets."""

    mask: int
    nodes: tuple[Node, ...]
    pos: int  # the true literals of the atoms it adds
    neg: int  # the false literals of the atoms it deletes


class _Action(NamedTuple):
    mask: int
    nodes: tuple[Node, ...]
    pos: int
    neg: int
    effects: tuple[_Effect, ...]
    reads: int  # every literal the step reads (conditions' atoms both ways)


class AdlRuns(Numbered):
    """The task with atoms numbered, its steps compiled to masks and formula nodes (Runs)."""

    def __init__(self, task: Task, deadline: Deadline | None = None) -> None:
        super().__init__(task)
        # compiling a formula of a million nodes takes seconds: polled per node (_tree)
        self.deadline = deadline or Deadline(None)
        self._tree_size = 0
        self.actions = [self._action(s) for s in task.steps]
        self.pre = [self._unbits(a.reads) for a in self.actions]
        goal_literals = list(dict.fromkeys(self.literal_of[f] for f in task.goal_literals()))
        self.goal = tuple(goal_literals)
        self.goal_set = frozenset(goal_literals)
        self.goal_mask = bits_of(self.literal_of[f] for f in task.goal)
        self.goal_nodes = tuple(self._node(f) for f in task.goal_formulas)
        # the plan's run, with the conditional effects that fire there (states_backwards)
        self.eff = [tuple(self.literal_of[f] for f in task.made(j)) for j in range(self.n)]
        # per step: both literals of every atom it reads (a run that differs from another
        # only in atoms a step does not read sees that step do the same in both)
        even = int("01" * len(self.atoms) or "0", 2)
        self.read_atoms = [a.reads | (a.reads & even) << 1 | (a.reads >> 1) & even
                           for a in self.actions]
        # per atom: the steps that read it, in plan order
        self.readers: list[list[int]] = [[] for _ in self.atoms]
        for j, action in enumerate(self.actions):
            for atom in sorted(_atoms_of(action.reads)):
                self.readers[atom].append(j)
        # what a step does depends only on the literals it reads: its results, memoised by
        # those literals, serve every run that reaches the step with the same ones
        self._relaxed_adds: list[dict[int, int]] = [{} for _ in self.actions]
        self._results: list[dict[int, tuple[bool, int, int]]] = [{} for _ in self.actions]

    def step(self, bits: int, t: int) -> AdlStep:
        return AdlStep(self, bits, t)

    def necessary_steps(self, passed: Callable[[], bool]) -> set[int]:
        """None are taken as necessary (the empty set is sound): a disjunctive precondition
        needs no one literal, and a conditional effect that makes a literal false in the plan
        may not fire in another subsequence."""
        return set()

    def starts_leaving_out(self) -> Iterator[tuple[int, int, int]]:
        """The runs that leave out a step start at 0, from s_0: a conditional effect may fire
        in the relaxed run where it did not in the plan, so the plan's prefix is no start."""
        start = bits_of(self.init)
        for _ in range(self.n):
            yield start, start, 0

    @staticmethod
    def _unbits(bits: int) -> tuple[int, ...]:
        return tuple(i for i in range(bits.bit_length()) if bits >> i & 1)


    def _node(self, formula: Junction) -> Node:
        self._tree_size = 0
        tree = self._tree(formula)
        # Python compiles the whole tree in one call, which no poll can cut: it starts only
        # when it fits in the time left
        self.deadline.starting(self._tree_size, SECONDS_PER_COMPILED_PART,
                               "compiling the plan's formulas")
        return compile_tree(tree)

    def _tree(self, formula: Junction) -> Tree:
        self._tree_size += 1 + len(formula.parts)
        self.deadline.poll(1 + len(formula.parts), lambda: "compiling the plan's formulas")
        facts = [p for p in formula.parts if isinstance(p, Fact)]
        nodes = tuple(self._tree(p) for p in formula.parts if isinstance(p, Junction))
        return formula.kind == "and", bits_of(self.literal_of[f] for f in facts), nodes

    def _condition(self, parts: tuple[Formula, ...]) -> tuple[int, tuple[Node, ...]]:
        mask = bits_of(self.literal_of[p] for p in parts if isinstance(p, Fact))
        return mask, tuple(self._node(p) for p in parts if isinstance(p, Junction))

    def _action(self, step: Step) -> _Action:
        index = self.literal_of
        effects = []
        reads = bits_of(index[f] for f in step.precondition)
        reads |= bits_of(index[f] for f in step.literals() if f not in step.precondition)
        for effect in step.conditional:
            mask, nodes = self._condition(effect.condition)
            effects.append(_Effect(mask, nodes, bits_of(index[Fact(a)] for a in effect.add),
                                   bits_of(index[Fact(a, False)] for a in effect.delete)))
            both = bits_of(i for f in effect.literals() for i in (index[f], index[f] ^ 1))
            reads |= both
        mask = bits_of(index[f] for f in step.precondition)
        return _Action(mask, tuple(self._node(f) for f in step.formulas),
                       bits_of(index[Fact(a)] for a in step.add),
                       bits_of(index[Fact(a, False)] for a in step.delete), tuple(effects), reads)

    # -- the runs --------------------------------------------------------------------------

    def applicable(self, j: int, bits: int) -> bool:
        action = self.actions[j]
        return bits & action.mask == action.mask and all(n(bits) for n in action.nodes)

    def result(self, j: int, bits: int, memo: bool = True) -> tuple[bool, int, int]:
        """Whether step j is applicable in state `bits`, and if so the literals it clears and
        sets (deletes first, then adds, with the conditional effects that fire). `memo`: the
        runs from the plan's states meet the same literals again; a negated run seldom does,
        and memoising its results would only hold memory."""
        key = bits & self.actions[j].reads
        known = self._results[j].get(key)
        if known is not None:
            return known
        action = self.actions[j]
        if not self.applicable(j, bits):
            answer = (False, 0, 0)
        else:
            pos, neg = action.pos, action.neg
            for effect in action.effects:
                if (bits & effect.mask == effect.mask
                        and all(n(bits) for n in effect.nodes)):
                    pos |= effect.pos
                    neg |= effect.neg
            neg &= ~(pos << 1)
            answer = (True, (pos << 1) | (neg >> 1), pos | neg)
        if memo:
            self._results[j][key] = answer
        return answer

    def relax(self, j: int, literals: int, memo: bool = True) -> int:
        """The relaxed step: the literals after it, if it may fire (else unchanged)."""
        return literals | self.relaxed_adds(j, literals, memo)

    def relaxed_adds(self, j: int, literals: int, memo: bool = True) -> int:
        """The literals the relaxed step j adds to `literals` (none if it may not fire);
        `memo` as for result()."""
        key = literals & self.actions[j].reads
        added = self._relaxed_adds[j].get(key)
        if added is None:
            added = self.relaxed_effects(j, literals) if self.applicable(j, literals) else 0
            if memo:
                self._relaxed_adds[j][key] = added
        return added

    def relaxed_effects(self, j: int, literals: int) -> int:
        """What relaxed_adds gives when step j is applicable: its effects and those of the
        conditional effects whose condition holds over `literals`."""
        action = self.actions[j]
        added = action.pos | (action.neg & ~(action.pos << 1))
        for effect in action.effects:
            if (literals & effect.mask == effect.mask
                    and all(n(literals) for n in effect.nodes)):
                added |= effect.pos | effect.neg
        return added

    def reaches_goal(self, final: int) -> bool:
        return (final & self.goal_mask == self.goal_mask
                and all(n(final) for n in self.goal_nodes))

    def relaxed_final(self, start: int, first: int, skip: int = -1) -> int:
        literals = start
        for j in range(first, self.n):
            if j != skip:
                literals = self.relax(j, literals)
        return literals

    def greedy_reaches(self, start: int, first: int, skip: int = -1) -> bool:
        state = start
        for j in range(first, self.n):
            if j != skip:
                applicable, clear, made = self.result(j, state)
                if applicable:
                    state = (state & ~clear) | made
        return self.reaches_goal(state)

    def greedy_over(self, steps: Sequence[int]) -> Callable[[int, Sequence[int], int], int]:
        """Literals.greedy_over for formulas and conditional effects: run(base, flips, i)
        runs from each start base ^ flips[q], beginning at steps[i], and bit q of what it
        returns tells whether that run reaches the goal. One run at a time: an effect's
        condition is a formula over the whole state, which the by-literal masks of the
        STRIPS runs cannot test for many runs at once."""
        def run(base: int, flips: Sequence[int], first: int) -> int:
            reached = 0
            for q, flip in enumerate(flips):
                state = base ^ flip
                for j in steps[first:]:
                    applicable, clear, made = self.result(j, state, memo=False)
                    if applicable:
                        state = (state & ~clear) | made
                if self.reaches_goal(state):
                    reached |= 1 << q
            return reached

        return run

    def greedy_reads(self, start: int, steps: Iterable[int]) -> tuple[bool, int]:
        """As greedy_reaches, and the start literals the run read before anything overwrote
        them: the literals of the steps it ran, read as `reads` says."""
        state, written, read = start, 0, 0
        for j in steps:
            applicable, clear, made = self.result(j, state)
            if applicable:
                read |= self.actions[j].reads & ~written
                state = (state & ~clear) | made
                written |= clear | made
        read |= bits_of(self.goal) & ~written
        return self.reaches_goal(state), read

    def next_reader(self, literals: int, j: int) -> int:
        """The first step from j on that reads an atom of `literals` (n: none does)."""
        first = self.n
        for atom in _atoms_of(literals):
            readers = self.readers[atom]
            i = bisect_left(readers, j)
            if i < len(readers) and readers[i] < first:
                first = readers[i]
        return first


def _atoms_of(literals: int) -> set[int]:
    atoms = set()
    while literals:
        low = literals & -literals
        atoms.add((low.bit_length() - 1) >> 1)
        literals ^= low
    return atoms


class AdlStep:
    """What the tests need to know about one step t of an ADL task, computed once: the
    relaxed and greedy runs from s_t, kept before each later step, so that a run with one
    fact negated is followed only through the steps that read where it differs."""

    def __init__(self, lits: AdlRuns, bits: int, t: int) -> None:
        self.lits, self.bits, self.t = lits, bits, t
        literals = bits
        self.relaxed_before: list[int] = []
        self.relaxed_added: list[int] = []
        state = bits
        self.greedy_before: list[int] = []
        self.wrote: list[int] = []
        self.relaxed_applicable: list[bool] = []
        for j in range(t + 1, lits.n):
            self.relaxed_before.append(literals)
            added = lits.relaxed_adds(j, literals)
            self.relaxed_applicable.append(bool(added) or lits.applicable(j, literals))
            self.relaxed_added.append(added)
            literals |= added
            self.greedy_before.append(state)
            applicable, clear, made = lits.result(j, state)
            if applicable:
                state = (state & ~clear) | made
            self.wrote.append(clear | made)
        self.relaxed_before.append(literals)
        self.greedy_before.append(state)
        if not lits.reaches_goal(literals):
            self.droppable: bool | None = False
        else:
            self.droppable = True if lits.reaches_goal(state) else None

    def worth_asking(self, consumed: set[int], state: set[int]) -> list[int]:
        """The negations (read later, false in s_t) to ask about: all of them, since the
        bound on the last producer that lets a STRIPS step refute most of them in bulk is
        left out here (a disjunctive goal has no one missing fact to bound by)."""
        return [n for n in consumed if n not in state]

    def demands(self, negation: int) -> bool | None:
        """Does the fact negation ^ 1, holding before t, demand t? None: search must tell."""
        return by_the_runs(self, negation)

    def flipped_relaxed_reaches(self, negation: int) -> bool:
        """The relaxed run from s_t with the fact negated, as the literals it has more
        (`plus`) and fewer (`minus`) than the run from s_t: a step that reads the atom of
        neither does the same in both runs, and only takes from `minus` what it adds. The
        relaxed test is monotone in the literals, so a step that reads no literal of `minus`
        is applicable if it was in the run from s_t (only its conditional effects are
        evaluated), and one that reads none of `plus` stays inapplicable if it was."""
        lits, t = self.lits, self.t
        before, added, applicable = self.relaxed_before, self.relaxed_added, self.relaxed_applicable
        read_atoms, actions = lits.read_atoms, lits.actions
        plus, minus = 1 << negation, 1 << (negation ^ 1)
        differ = plus | minus
        for k in range(t + 1, lits.n):
            i = k - t - 1
            if not read_atoms[k] & differ:
                if minus & added[i]:
                    minus ^= minus & added[i]
                    differ = plus | minus
                    if not differ:
                        break
                continue
            plus ^= plus & before[i]
            literals = (before[i] | plus) & ~minus
            reads = actions[k].reads
            if applicable[i] and not minus & reads:
                after = literals | lits.relaxed_effects(k, literals)
            elif not applicable[i] and not plus & reads:
                after = literals
            else:
                after = lits.relax(k, literals, memo=False)
            plus, minus = after & ~before[i + 1], before[i + 1] & ~after
            differ = plus | minus
            if not differ:
                break
        return lits.reaches_goal((before[-1] | plus) & ~minus)

    def flipped_greedy_reaches(self, negation: int) -> bool:
        """The greedy run from s_t with the fact negated, as the atoms where its state
        differs from the run from s_t: a step that reads none of them does the same in both
        runs, and makes those it writes equal."""
        lits, t = self.lits, self.t
        before, wrote = self.greedy_before, self.wrote
        differ = 1 << negation | 1 << (negation ^ 1)
        j = t + 1
        while True:
            k = lits.next_reader(differ, j)
            for i in range(j - t - 1, k - t - 1):
                differ &= ~wrote[i]
                if not differ:
                    break
            if k >= lits.n or not differ:
                return lits.reaches_goal(before[-1] ^ differ)
            state = before[k - t - 1] ^ differ
            applicable, clear, made = lits.result(k, state, memo=False)
            if applicable:
                state = (state & ~clear) | made
            differ = state ^ before[k - t]
            j = k + 1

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
  holds over any superset of it.
- The last-producer bound, in bulk (AdlStep.candidates). STRIPS refutes a negation read
  first after the last producer of a goal fact the relaxed run misses. Here a goal conjunct
  (a goal fact, or a literal a goal formula holds through "and" alone) that the relaxed run
  from s_t misses is traced back through the effects that may make it (AdlRuns.sources,
  where a condition on a literal no step writes rules an effect out, or keys it to the one
  question that negates that literal) and through what each of them lacks over the run from
  s_t (AdlRuns.needs); only the negations every missing conjunct leads back to are asked,
  the others are refuted as the relaxed run would (miconic p05: 2,700 of 162,000 asked).
- Witness. The greedy run applies each applicable step with the effects that fire in its
  own state: a real run, so reaching the goal is a witness.
- Shared runs. A run with one fact negated is followed as its difference from the run from
  s_t (kept before each later step): a step that reads no atom where the two differ (in a
  precondition, formula or condition) is applicable in both or neither, fires the same
  effects, and so only shrinks the difference (the relaxed run: by what it adds; the greedy
  run: by the atoms it writes). Only the steps that read the difference are evaluated, and
  the result is exactly that of the negated run. Where a step reads the difference, its
  precondition over the run from s_t is read once per step t (_stays; AdlRuns.settling
  keeps what it reads across the steps t, by the literals the precondition reads): for one
  literal changed, exactly (critical: its removal alone fails it; enabling: its addition
  alone makes it hold), for more, soundly (a support, over any superset of which it holds;
  what it needs, AdlRuns.needs), so that it is settled for the negated run without
  evaluating it, and when no effect's condition reads the difference its effects are those
  of the run from s_t. The greedy run is asked first: it holds only literals the relaxed
  run holds, so its yes leaves the relaxed test nothing.
- Runs taken together. The negated runs of up to BATCH of a step's questions are followed
  at once (AdlStep._greedy_together, _relaxed_together), their states held by literal: bit
  q of a literal's slice tells whether run q holds it, and a formula compiled over slices
  (formulas.compile_slices) tests every run in one evaluation. Each run is exactly the one
  it stands for, so the answers are those of the runs alone; on miconic-fulladl p05, where
  a negated fact changes what most later steps read, the whole explanation takes 0.78 of
  the CPU it took with the runs one at a time.
- Necessity (_Necessity), by the fixpoint of runs/necessity.py on what a step surely needs
  (its precondition's mask and the literals its formulas hold through "and" alone: a
  disjunction needs no one literal) and surely makes (its unconditional effects, less a
  delete an effect of it may undo), with every effect that may make a literal, conditional
  ones included, as its achievers.
- A step whose droppability the greedy witness shows reads like STRIPS, with the literals a
  step reads (its formulas' literals, its conditions' atoms either way) in place of its
  preconditions.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Callable, Iterable, Iterator, Sequence
from types import CodeType
from typing import NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.task.model import Fact, Formula, Junction, Step, Task
from aspexplain.task.runs.formulas import (
    SECONDS_PER_COMPILED_PART,
    Node,
    SliceNode,
    Tree,
    compile_slices,
    compile_tree,
)
from aspexplain.task.runs.necessity import necessary_steps
from aspexplain.task.runs.numbering import Numbered, bits_of, ones

# next_reader and next_producer look up more literals than this one step at a time, fewer
# literal by literal
_FEW = 4
# the negated runs' results kept (AdlRuns.result): at most this many bytes of keys and entries,
# about 24 MiB more than the plan's runs keep on miconic-fulladl p05, and a bound on a longer
# plan's
SPARE_MEMO = 1 << 26
MEMO_ENTRY = 120  # bytes of an entry besides its key: the dict's slot, the int's header, the value


class _Effect(NamedTuple):
    """A conditional effect: its condition (a literal mask and nodes), what it sets."""

    mask: int
    nodes: tuple[Node, ...]
    pos: int  # the true literals of the atoms it adds
    neg: int  # the false literals of the atoms it deletes
    trees: tuple[Tree, ...]  # the formulas of `nodes`, as trees (_needs)


class _Action(NamedTuple):
    mask: int
    nodes: tuple[Node, ...]
    pos: int
    neg: int
    effects: tuple[_Effect, ...]
    reads: int  # every literal the step reads (conditions' atoms both ways)
    trees: tuple[Tree, ...]  # the formulas of `nodes`, as trees (_critical, _enabling, _needs)
    conditions: int  # both literals of every atom its effects' conditions read


class _Sliced(NamedTuple):
    """A step compiled for many runs at once (AdlRuns.sliced): its precondition's literals
    and formulas, its unconditional effects, and per conditional effect its condition's
    literals and formulas and what it sets."""

    mask: tuple[int, ...]
    nodes: tuple[SliceNode, ...]
    pos: tuple[int, ...]
    neg: tuple[int, ...]
    # per conditional effect: its condition's literals and formulas, the true literals of
    # the atoms it adds, the false ones of those it deletes, and both (what it adds to a
    # relaxed run)
    effects: tuple[tuple[tuple[int, ...], tuple[SliceNode, ...], tuple[int, ...],
                         tuple[int, ...], tuple[int, ...]], ...]
    relaxed: tuple[int, ...]  # what the relaxed step adds unconditionally (relaxed_effects)


# a step's questions go through the greedy runs together (AdlStep.flipped_greedy_reaches)
# when at least this many are left, and at most this many at a time
BATCH_FROM, BATCH = 4, 64


class AdlRuns(Numbered):
    """The task with atoms numbered, its steps compiled to masks and formula nodes (Runs)."""

    def __init__(self, task: Task, deadline: Deadline | None = None,
                 spare_memo: int = SPARE_MEMO) -> None:
        super().__init__(task)
        # compiling a formula of a million nodes takes seconds: polled per node (_tree)
        self.deadline = deadline or Deadline(None)
        self._tree_size = 0
        self._compiled: dict[Junction, tuple[Node, Tree]] = {}
        self._codes: dict[str, CodeType] = {}  # compile_tree's, per shape
        self.actions = [self._action(s) for s in task.steps]
        self.pre = [tuple(ones(a.reads)) for a in self.actions]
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
        # the last-producer bound (AdlStep.demands): per literal, the steps that read it and
        # those with it among their effects (AdlStep.flipped_relaxed_reaches)
        self.producers: list[list[int]] = [[] for _ in range(2 * len(self.atoms))]
        self.consumers: list[list[int]] = [[] for _ in range(2 * len(self.atoms))]
        self.makes: list[int] = []  # per step, every literal its effects may make
        written = 0
        for j, action in enumerate(self.actions):
            made = action.pos | action.neg
            for effect in action.effects:
                made |= effect.pos | effect.neg
            written |= made
            self.makes.append(made)
            for literal in ones(made):
                self.producers[literal].append(j)
            for literal in ones(action.reads):
                self.consumers[literal].append(j)
        # the literals of the atoms no step writes: in a run over the plan's steps from s_t
        # with one fact negated, each holds as in s_0 but for that fact
        self.static = ((1 << 2 * len(self.atoms)) - 1) & ~(
            written | (written & even) << 1 | (written >> 1) & even)
        self.goal_conjuncts = self._goal_conjuncts(task)
        self.sources = self._sources()
        self.last_producer, self.keyed_producer = self._goal_producers()
        self.goal_by_last = sorted((self.last_producer.get(g, -1), g)
                                   for g in ones(self.goal_conjuncts))
        # what a step does depends only on the literals it reads: its results, memoised by
        # those literals, serve every run that reaches the step with the same ones
        self._relaxed_adds: list[dict[int, int]] = [{} for _ in self.actions]
        self._results: list[dict[int, tuple[bool, int, int]]] = [{} for _ in self.actions]
        self._spare_memo = spare_memo  # bytes left for the negated runs' results (_spare)
        # per step, the literals its precondition reads (its mask, its formulas'), and the
        # sets that settle it, kept by those literals of a state (settling)
        self.precondition_reads = [a.mask | _literals_of(a.trees) for a in self.actions]
        self._settling: list[dict[tuple[bool, bool, int], int]] = [{} for _ in self.actions]
        # the steps and the goal compiled for many runs at once, when first asked (sliced)
        self._sliced: list[_Sliced | None] = [None] * self.n
        self._slice_codes: dict[str, CodeType] = {}
        self._goal_sliced: tuple[tuple[int, ...], tuple[SliceNode, ...]] | None = None

    def _goal_conjuncts(self, task: Task) -> int:
        """The goal's literal conjuncts: its facts and the literals its formulas hold through
        "and" alone (miconic's goal (and (served p0) ...)). The goal holds over a set of
        literals only if each of them is in it."""
        conjuncts = self.goal_mask
        formulas = list(task.goal_formulas)
        while formulas:
            formula = formulas.pop()
            if formula.kind == "and":
                for part in formula.parts:
                    if isinstance(part, Fact):
                        conjuncts |= 1 << self.literal_of[part]
                    else:
                        formulas.append(part)
        return conjuncts

    def _sources(self) -> list[list[tuple[int, int, int]]]:
        """Per literal, the effects that may make it in a relaxed run over the plan's steps
        from s_t with one fact negated, in plan order: (step, effect index, -1 for the
        unconditional effects; key), where key is -1, or l when that effect fires only in the
        runs whose negation is l.

        A conditional effect fires only when the literals of its condition hold. Those of an
        atom no step writes (`static`) hold in such a run exactly as in s_0 (s_t agrees with
        it there), but for the negated fact and its negation: so an effect with two of them
        false in s_0 never fires, and one with one, l, fires only in the runs that negate
        l ^ 1. Miconic's stop at floor f serves p only when (destin p f), which holds for one
        floor: without this, every stop would make every (served p). An unconditional delete
        of an atom the step also adds makes nothing (relaxed_effects)."""
        sources: list[list[tuple[int, int, int]]] = [[] for _ in range(2 * len(self.atoms))]
        off_init = self.static & ~bits_of(self.init)
        for j, action in enumerate(self.actions):
            for literal in ones(action.pos | (action.neg & ~(action.pos << 1))):
                sources[literal].append((j, -1, -1))
            for e, effect in enumerate(action.effects):
                off = effect.mask & off_init
                if off & (off - 1):
                    continue
                key = off.bit_length() - 1
                for literal in ones(effect.pos | effect.neg):
                    sources[literal].append((j, e, key))
        return sources

    def _goal_producers(self) -> tuple[dict[int, int], dict[int, dict[int, int]]]:
        """Per goal conjunct g, the last step that may make it in a run from s_t with one fact
        negated (absent: none), and, per literal l, the last step that may make it only when
        l is the negation (_sources; AdlStep.demands)."""
        last: dict[int, int] = {}
        keyed: dict[int, dict[int, int]] = {}
        for g in ones(self.goal_conjuncts):
            for j, _, key in self.sources[g]:
                if key < 0:
                    last[g] = j
                else:
                    keyed.setdefault(g, {})[key] = j
        return last, keyed

    def needs(self, j: int, e: int, literals: int) -> int | None:
        """For effect e of step j (-1: its unconditional ones), which do not happen over
        `literals`: literals of which a set D must hold one for them to happen over
        `literals` and D (None: they happen). The step's precondition and the effect's
        condition are a conjunction; a failing conjunct is enough (_needs)."""
        action = self.actions[j]
        missing = action.mask & ~literals
        if missing:
            return missing & -missing
        for tree in action.trees:
            need = _needs(tree, literals)
            if need is not None:
                return need
        if e < 0:
            return None
        effect = action.effects[e]
        missing = effect.mask & ~literals
        if missing:
            return missing & -missing
        for tree in effect.trees:
            need = _needs(tree, literals)
            if need is not None:
                return need
        return None

    def step(self, bits: int, t: int) -> AdlStep:
        return AdlStep(self, bits, t)

    def necessary_steps(self, passed: Callable[[], bool]) -> set[int]:
        """Steps in every valid subsequence: the fixpoint of runs/necessity.py on what a step
        surely needs and surely makes (_Necessity), which keeps its argument sound here."""
        return necessary_steps(_Necessity(self), passed)

    def starts_leaving_out(self) -> Iterator[tuple[int, int, int]]:
        """The runs that leave out a step start at 0, from s_0: a conditional effect may fire
        in the relaxed run where it did not in the plan, so the plan's prefix is no start."""
        start = bits_of(self.init)
        for _ in range(self.n):
            yield start, start, 0


    def _node(self, formula: Junction) -> Node:
        return self._node_and_tree(formula)[0]

    def _node_and_tree(self, formula: Junction) -> tuple[Node, Tree]:
        """The formula as a tree over literal masks and compiled to one test, once per ground
        formula: the steps of one action with the same arguments (miconic's stops at a
        floor) have the same formulas."""
        known = self._compiled.get(formula)
        if known is not None:
            return known
        self._tree_size = 0
        tree = self._tree(formula)
        # Python compiles the whole tree in one call, which no poll can cut: it starts only
        # when it fits in the time left
        self.deadline.starting(self._tree_size, SECONDS_PER_COMPILED_PART,
                               "compiling the plan's formulas")
        known = self._compiled[formula] = compile_tree(tree, self._codes), tree
        return known

    def _tree(self, formula: Junction) -> Tree:
        self._tree_size += 1 + len(formula.parts)
        self.deadline.poll(1 + len(formula.parts), lambda: "compiling the plan's formulas")
        facts = [p for p in formula.parts if isinstance(p, Fact)]
        nodes = tuple(self._tree(p) for p in formula.parts if isinstance(p, Junction))
        return formula.kind == "and", bits_of(self.literal_of[f] for f in facts), nodes

    def _condition(self, parts: tuple[Formula, ...]
                   ) -> tuple[int, tuple[Node, ...], tuple[Tree, ...]]:
        mask = bits_of(self.literal_of[p] for p in parts if isinstance(p, Fact))
        compiled = [self._node_and_tree(p) for p in parts if isinstance(p, Junction)]
        return mask, tuple(node for node, _ in compiled), tuple(tree for _, tree in compiled)

    def _action(self, step: Step) -> _Action:
        index = self.literal_of
        effects = []
        conditions = 0
        reads = bits_of(index[f] for f in step.precondition)
        reads |= bits_of(index[f] for f in step.literals() if f not in step.precondition)
        for effect in step.conditional:
            mask, nodes, trees = self._condition(effect.condition)
            effects.append(_Effect(mask, nodes, bits_of(index[Fact(a)] for a in effect.add),
                                   bits_of(index[Fact(a, False)] for a in effect.delete), trees))
            both = bits_of(i for f in effect.literals() for i in (index[f], index[f] ^ 1))
            reads |= both
            conditions |= both
        mask = bits_of(index[f] for f in step.precondition)
        compiled = [self._node_and_tree(f) for f in step.formulas]
        return _Action(mask, tuple(node for node, _ in compiled),
                       bits_of(index[Fact(a)] for a in step.add),
                       bits_of(index[Fact(a, False)] for a in step.delete), tuple(effects), reads,
                       tuple(tree for _, tree in compiled), conditions)

    # -- the runs --------------------------------------------------------------------------

    def applicable(self, j: int, bits: int) -> bool:
        action = self.actions[j]
        return bits & action.mask == action.mask and all(n(bits) for n in action.nodes)

    def result(self, j: int, bits: int, negated: bool = False) -> tuple[bool, int, int]:
        """Whether step j is applicable in state `bits`, and if so the literals it clears and
        sets (deletes first, then adds, with the conditional effects that fire). The runs
        from the plan's states meet the same literals again and again, and their results
        are kept. A `negated` run (one with a fact negated) meets them less often, but still
        mostly: on miconic-fulladl p05, 31,141 of the greedy negated runs' 40,571
        evaluations met a step with literals it had met before, 3,913 of airport p05's
        4,574. So theirs are kept too, while the keys kept stay within the spare memo's
        bytes (SPARE_MEMO unless the runs were given another; _spare)."""
        key = bits & self.actions[j].reads
        known = self._results[j].get(key)
        if known is not None:
            return known
        answer = self.applied(j, bits) if self.applicable(j, bits) else (False, 0, 0)
        if not negated or self._spare(key):
            self._results[j][key] = answer
        return answer

    def _spare(self, key: int) -> bool:
        """Whether a negated run's result for `key` may be kept (result): each takes the key's
        bytes and about MEMO_ENTRY more, out of what is left of SPARE_MEMO."""
        cost = MEMO_ENTRY + key.bit_length() // 8
        if cost > self._spare_memo:
            return False
        self._spare_memo -= cost
        return True

    def applied(self, j: int, bits: int) -> tuple[bool, int, int]:
        """result() for step j applicable in state `bits`."""
        action = self.actions[j]
        pos, neg = action.pos, action.neg
        for effect in action.effects:
            if (bits & effect.mask == effect.mask
                    and all(n(bits) for n in effect.nodes)):
                pos |= effect.pos
                neg |= effect.neg
        neg &= ~(pos << 1)
        return True, (pos << 1) | (neg >> 1), pos | neg

    def relax(self, j: int, literals: int, negated: bool = False) -> int:
        """The relaxed step: the literals after it, if it may fire (else unchanged)."""
        return literals | self.relaxed_adds(j, literals, negated)

    def relaxed_adds(self, j: int, literals: int, negated: bool = False) -> int:
        """The literals the relaxed step j adds to `literals` (none if it may not fire);
        `negated` as for result() (miconic p05's relaxed negated runs: 8,713 of 13,682 met
        before)."""
        key = literals & self.actions[j].reads
        added = self._relaxed_adds[j].get(key)
        if added is None:
            added = self.relaxed_effects(j, literals) if self.applicable(j, literals) else 0
            if not negated or self._spare(key):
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

    def greedy_over(self, steps: Sequence[int], after: int = -1
                    ) -> Callable[[int, Sequence[int], int], int]:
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
                    applicable, clear, made = self.result(j, state, negated=True)
                    if applicable:
                        state = (state & ~clear) | made
                if self.reaches_goal(state):
                    reached |= 1 << q
            return reached

        return run

    def greedy_reads(self, start: int, steps: Iterable[int], after: int = -1
                     ) -> tuple[bool, int]:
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

    def first_consumer_after(self, literal: int, t: int) -> int:
        """The first step after t that reads `literal` (n: none does)."""
        consumers = self.consumers[literal]
        i = bisect_right(consumers, t)
        return consumers[i] if i < len(consumers) else self.n

    def next_producer(self, literals: int, j: int) -> int:
        """The first step from j on with a literal of `literals` among its effects (n: none
        has)."""
        return _first_from(j, literals, self.makes, self.producers, ones)

    def support(self, j: int, literals: int) -> int:
        """Literals of `literals`, over which step j's precondition holds, over every set
        holding which it holds too (_support)."""
        action = self.actions[j]
        found = action.mask
        for tree in action.trees:
            part = _support(tree, literals)
            assert part is not None, "the precondition holds over the literals"
            found |= part
        return found

    def critical(self, j: int, literals: int) -> int:
        """Of the literals step j reads, those whose removal alone from `literals`, over which
        its precondition holds, makes it fail."""
        action = self.actions[j]
        found = action.mask
        for tree in action.trees:
            part = _critical(tree, literals)
            assert part is not None, "the precondition holds over the literals"
            found |= part
        return found

    def enabling(self, j: int, literals: int) -> int:
        """The literals whose addition alone to `literals`, over which step j's precondition
        fails, makes it hold (a conjunction: what each failing conjunct needs)."""
        action = self.actions[j]
        missing = action.mask & ~literals
        if missing & (missing - 1):
            return 0
        found = missing or -1
        for tree in action.trees:
            part = _enabling(tree, literals)
            if part is not None:
                found &= part
                if not found:
                    return 0
        return found

    def sliced(self, k: int) -> _Sliced:
        """Step k compiled for many runs at once (compile_slices), once."""
        known = self._sliced[k]
        if known is None:
            action, codes = self.actions[k], self._slice_codes
            effects = tuple((tuple(ones(e.mask)),
                             tuple(compile_slices(tree, codes) for tree in e.trees),
                             tuple(ones(e.pos)), tuple(ones(e.neg)), tuple(ones(e.pos | e.neg)))
                            for e in action.effects)
            known = self._sliced[k] = _Sliced(
                tuple(ones(action.mask)),
                tuple(compile_slices(tree, codes) for tree in action.trees),
                tuple(ones(action.pos)), tuple(ones(action.neg)), effects,
                tuple(ones(action.pos | (action.neg & ~(action.pos << 1)))))
        return known

    def sliceable(self, k: int) -> bool:
        """Whether step k is compiled for many runs at once (sliced), or compiling it, one
        call into Python's compiler that no poll can cut, fits in the time left."""
        if self._sliced[k] is not None or self.deadline.end is None:
            return True
        action = self.actions[k]
        parts = sum(_parts(tree) for tree in action.trees)
        parts += sum(_parts(tree) for effect in action.effects for tree in effect.trees)
        return self.deadline.affords(parts * SECONDS_PER_COMPILED_PART)

    def goal_sliced(self) -> tuple[tuple[int, ...], tuple[SliceNode, ...]]:
        """The goal compiled for many runs at once: its literals and its formulas."""
        if self._goal_sliced is None:
            trees = [self._node_and_tree(f)[1] for f in self.task.goal_formulas]
            self._goal_sliced = (tuple(ones(self.goal_mask)), tuple(
                compile_slices(tree, self._slice_codes) for tree in trees))
        return self._goal_sliced

    def settling(self, k: int, base: int, holds: bool, one: bool) -> int:
        """What settles step k's precondition, which holds (`holds`) or fails over `base`,
        for literals taken away (holds) or added (fails), one (`one`) or more: one, exactly
        (critical, enabling: the literals whose removal alone fails it, whose addition alone
        makes it hold); more, soundly (support: it holds over any set with those literals;
        needs: it fails over base and any set of literals none of which is needed).

        Each depends only on the literals of base that the precondition reads, and the runs
        from different steps t meet the same ones before step k again and again (miconic-
        fulladl p05: 8,071 sets asked, 4,603 different): kept by them, within SPARE_MEMO as
        result() keeps a negated run's results."""
        key = base & self.precondition_reads[k]
        memo = self._settling[k]
        known = memo.get((holds, one, key))
        if known is not None:
            return known
        if holds:
            known = self.critical(k, base) if one else self.support(k, base)
        else:
            found = self.enabling(k, base) if one else self.needs(k, -1, base)
            assert found is not None, "the precondition fails over base"
            known = found
        if self._spare(key):
            memo[(holds, one, key)] = known
        return known

    def next_reader(self, literals: int, j: int) -> int:
        """The first step from j on that reads an atom of `literals` (n: none does)."""
        return _first_from(j, literals, self.read_atoms, self.readers, _atoms_of)


def _needs(tree: Tree, literals: int) -> int | None:
    """None if the formula holds over `literals`; else literals of which any set D that makes
    it hold over `literals` and D has one: all of an "or"'s (each of its parts fails), one
    failing part's of an "and" (its lowest missing literal, or its first failing child's)."""
    is_and, mask, children = tree
    if is_and:
        missing = mask & ~literals
        if missing:
            return missing & -missing
        for child in children:
            need = _needs(child, literals)
            if need is not None:
                return need
        return None
    if literals & mask:
        return None
    found = mask
    for child in children:
        need = _needs(child, literals)
        if need is None:
            return None
        found |= need
    return found


def _support(tree: Tree, literals: int) -> int | None:
    """None if the formula fails over `literals`; else literals of them over any set holding
    which it holds (it is monotone): an "and"'s parts' all, an "or"'s first holding part's."""
    is_and, mask, children = tree
    if is_and:
        if literals & mask != mask:
            return None
        found = mask
        for child in children:
            part = _support(child, literals)
            if part is None:
                return None
            found |= part
        return found
    hit = literals & mask
    if hit:
        return hit & -hit
    for child in children:
        part = _support(child, literals)
        if part is not None:
            return part
    return None


def _critical(tree: Tree, literals: int) -> int | None:
    """None if the formula fails over `literals`; else the literals whose removal alone
    makes it fail. It is monotone (negation normal form), and a removal changes only the
    leaves of that literal: an "and" fails when one of its parts does (the union of theirs),
    an "or" when every part that holds does (the intersection)."""
    is_and, mask, children = tree
    if is_and:
        if literals & mask != mask:
            return None
        found = mask
        for child in children:
            part = _critical(child, literals)
            if part is None:
                return None
            found |= part
        return found
    hit = literals & mask
    if hit & (hit - 1):
        return 0  # two literals hold: no one removal fails both
    common = hit or None
    for child in children:
        part = _critical(child, literals)
        if part is not None:
            common = part if common is None else common & part
            if not common:
                return 0
    return common


def _enabling(tree: Tree, literals: int) -> int | None:
    """None if the formula holds over `literals`; else the literals whose addition alone
    makes it hold (-1: any): an "or" holds when one of its parts does (the union), an "and"
    when every part that fails does (the intersection)."""
    is_and, mask, children = tree
    if not is_and:
        if literals & mask:
            return None
        found = mask
        for child in children:
            part = _enabling(child, literals)
            if part is None:
                return None
            found |= part
        return found
    missing = mask & ~literals
    failing = bool(missing)
    found = 0 if missing & (missing - 1) else missing or -1
    for child in children:
        part = _enabling(child, literals)
        if part is not None:
            failing = True
            found &= part
    return found if failing else None


class _Batches:
    """Negations waiting to be run together, in the order given, and what their runs gave
    (`known`). `missed`, if given, is where the negations whose runs miss the goal wait
    next (the relaxed runs of those the greedy runs missed)."""

    def __init__(self, missed: _Batches | None = None) -> None:
        self.waiting: list[int] = []
        self.taken = 0  # how many of `waiting` have been looked at for a batch
        self.known: dict[int, bool] = {}
        self.missed = missed

    def wait(self, negations: list[int]) -> None:
        self.waiting, self.taken = negations, 0

    def reaches(self, negation: int, together: Callable[[list[int]], int | None],
                alone: Callable[[int], bool]) -> bool:
        """Whether the run with `negation` reaches the goal: known, or run `together` with
        up to BATCH - 1 of the negations waiting, not yet run, when at least BATCH_FROM go
        (None from it: they cannot go together now), else `alone`."""
        known = self.known.get(negation)
        if known is not None:
            return known
        batch = [negation]
        waiting = self.waiting
        while self.taken < len(waiting) and len(batch) < BATCH:
            other = waiting[self.taken]
            self.taken += 1
            if other != negation and other not in self.known:
                batch.append(other)
        reached = together(batch) if len(batch) >= BATCH_FROM else None
        if reached is None:
            return alone(negation)
        for q, taken in enumerate(batch):
            self.known[taken] = bool(reached >> q & 1)
        if self.missed is not None:
            self.missed.waiting.extend(n for q, n in enumerate(batch) if not reached >> q & 1)
        return self.known[negation]


def _slices(start: int, negations: list[int], literals: int) -> tuple[list[int], int, int]:
    """The states of the runs from `start` with each of `negations` negated, by literal
    (slices[l]: bit q set when run q holds l), the bits of every run, and both literals of
    each negated atom (where the runs differ from the run from `start`)."""
    every = (1 << len(negations)) - 1
    text = format(start, "b")[::-1]  # bit l of start: every run holds l
    slices = [every if c == "1" else 0 for c in text] + [0] * (literals - len(text))
    differ = 0
    for q, negation in enumerate(negations):
        run = 1 << q
        slices[negation] |= run
        slices[negation ^ 1] &= ~run
        differ |= 1 << negation | 1 << (negation ^ 1)
    return slices, every, differ


def _holding(runs: int, mask: tuple[int, ...], nodes: tuple[SliceNode, ...],
             slices: list[int], every: int) -> int:
    """Of the bits of `runs`, those of the runs where the literals of `mask` and the
    formulas of `nodes` hold."""
    for literal in mask:
        runs &= slices[literal]
        if not runs:
            return 0
    for node in nodes:
        runs &= node(slices, every)
        if not runs:
            return 0
    return runs


def _parts(tree: Tree) -> int:
    """The nodes and literals of a tree: the measure of compiling it."""
    _, mask, children = tree
    return 1 + mask.bit_count() + sum(_parts(child) for child in children)


def _literals_of(trees: Iterable[Tree]) -> int:
    """Every literal of the trees' masks."""
    found = 0
    stack = list(trees)
    while stack:
        _, mask, children = stack.pop()
        found |= mask
        stack += children
    return found


def _atoms_of(literals: int) -> set[int]:
    atoms = set()
    while literals:
        low = literals & -literals
        atoms.add((low.bit_length() - 1) >> 1)
        literals ^= low
    return atoms


class _Necessity:
    """An ADL task as runs/necessity.py reads a STRIPS one, so that its argument holds: a step
    in a valid subsequence is applicable there, so it has every literal its precondition
    needs whatever the state: the literals of its mask and those its formulas hold through
    "and" alone (`pre`); and it makes `eff`: its unconditional adds, and its unconditional
    deletes of atoms no effect of it may add (deletes come first). A literal made false is
    made true again only by a step with some effect that may make it (`achievers`: every
    one that AdlRuns.sources does not rule out, conditional ones included). The goal needs
    its conjuncts."""

    def __init__(self, lits: AdlRuns) -> None:
        self.atoms, self.n, self.init = lits.atoms, lits.n, lits.init
        self.pre: list[tuple[int, ...]] = []
        self.eff: list[tuple[int, ...]] = []
        for action in lits.actions:
            needed = action.mask
            for tree in action.trees:
                needed |= _conjuncts(tree)
            self.pre.append(tuple(ones(needed)))
            may_add = action.pos
            for effect in action.effects:
                may_add |= effect.pos
            self.eff.append(tuple(ones(action.pos | (action.neg & ~(may_add << 1)))))
        self.goal = tuple(ones(lits.goal_conjuncts))
        self.goal_set = frozenset(self.goal)
        self.achievers: list[list[int]] = []
        for made in lits.sources:
            self.achievers.append(sorted({j for j, _, key in made if key < 0}))
        self.consumers: list[list[int]] = [[] for _ in range(2 * len(self.atoms))]
        for j, needed_literals in enumerate(self.pre):
            for literal in needed_literals:
                self.consumers[literal].append(j)


def _conjuncts(tree: Tree) -> int:
    """The literals a formula holds only with: those it has through "and" alone."""
    is_and, mask, children = tree
    if not is_and:
        return 0
    found = mask
    for child in children:
        found |= _conjuncts(child)
    return found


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
        # per later step and run, what settles its precondition where the runs differ (_stays)
        self._keep_sets: dict[tuple[int, bool], int] = {}
        self._bar_sets: dict[tuple[int, bool], int] = {}
        self._greedy_keep_sets: dict[tuple[int, bool], int] = {}
        self._greedy_bar_sets: dict[tuple[int, bool], int] = {}
        # the goal's literal conjuncts the relaxed run from s_t misses, the two whose last
        # producers come first, with those producers (demands)
        self.missing: list[tuple[int, int]] = []
        self.absent = lits.goal_conjuncts & ~literals
        if self.absent:
            self.missing = [(last, g) for last, g in lits.goal_by_last
                            if self.absent >> g & 1][:2]
        self._candidates: int | None = None
        # the negations whose greedy runs may go together (those asked: worth_asking) and
        # the relaxed runs' (those the greedy runs missed), with their answers so far
        self._relaxed = _Batches()
        self._greedy = _Batches(missed=self._relaxed)
        if not lits.reaches_goal(literals):
            self.droppable: bool | None = False
        else:
            self.droppable = True if lits.reaches_goal(state) else None

    def worth_asking(self, consumed: set[int], state: set[int]) -> list[int]:
        """The negations (read later, false in s_t) that `demands` does not refute in bulk:
        those among the candidates (`candidates`), when the relaxed run from s_t misses a goal
        conjunct; else all."""
        if not self.absent:
            asked = [n for n in consumed if n not in state]
        else:
            candidates = self.candidates()
            asked = [n for n in consumed if n not in state and candidates >> n & 1]
        # for the greedy runs to take together: these, and those decide_all asks when step t
        # may be left out (demanders._droppable_step: the facts of s_t read later whose
        # negation nothing later reads). Only which runs go together depends on the list.
        later = ([n ^ 1 for n in state if n in consumed and n ^ 1 not in consumed]
                 if self.droppable is not False else [])
        self._greedy.wait(asked + later)
        return asked

    def candidates(self) -> int:
        """The negations whose relaxed negated run may make every goal conjunct the relaxed
        run from s_t misses (`absent`): of every other, the relaxed test says no.

        Let R be the relaxed run from s_t, R_k its literals before step k, R' the run with the
        fact e = n ^ 1 negated (e taken out, n put in), and D_k = R'_k less R_k. Say that d
        before k leads back to n when d is n, or when some effect of a step j < k that may
        make d (AdlRuns.sources: one keyed to l only in the runs whose negation is l, and
        then n = l) has a literal d' of AdlRuns.needs(j, ., R_j) that before j leads back to
        n. Every d of D_k leads back to n before k. D_{t+1} is within {n}. A literal that
        step j adds to D is not in R_{j+1}, so the effect that makes it does not happen over
        R_j; it happens over R'_j, within R_j and D_j, so D_j holds a literal of what it
        needs there, which leads back to n before j. So a goal conjunct g that R misses and
        that does not lead back to n before the end stays missing from R': only the negations
        n to which each missing g leads back are candidates. In miconic, a passenger not
        served without step t leads back to where the lift must be for the stops that serve
        or board them, and to the floors it goes through: a few dozen of the thousand facts
        read later."""
        if self._candidates is None:
            candidates = -1
            for g in ones(self.absent):
                candidates &= self._leading_to(g)
                if not candidates:
                    break
            self._candidates = candidates
        return self._candidates

    def _leading_to(self, goal: int) -> int:
        """The literals to which `goal` before the end leads back (`candidates`), as bits."""
        lits, t = self.lits, self.t
        sources, before = lits.sources, self.relaxed_before
        found = 1 << goal
        looked: dict[int, int] = {}  # per literal, the steps t+1..k-1 whose effects were read
        stack = [(goal, lits.n)]
        while stack:
            d, k = stack.pop()
            low = looked.get(d, t + 1)
            if k <= low:
                continue
            looked[d] = k
            made = sources[d]
            for i in range(bisect_left(made, (low, -2, -2)), len(made)):
                j, e, key = made[i]
                if j >= k:
                    break
                if key >= 0:
                    found |= 1 << key
                    continue
                need = lits.needs(j, e, before[j - t - 1])
                if need is None:
                    # the effect happens over R_j, so d is in R from j + 1 on: no d of D
                    continue
                found |= need
                stack += [(n, j) for n in ones(need)]
        return found

    def demands(self, negation: int) -> bool | None:
        """Does the fact negation ^ 1, holding before t, demand t? None: search must tell.

        The last-producer bound, as for STRIPS, on the monotone relaxed run. Let R be the
        relaxed run from s_t and R' the one from s_t with the fact e = negation ^ 1 negated
        (e taken out, negation put in), and f the first step after t that reads `negation`
        (in a formula, a precondition or, either way, an effect's condition). Before step f,
        R' holds only literals of R and `negation`: by induction, a step that does not read
        `negation` tests formulas in negation normal form, which hold over R' only if over
        R' less `negation`, a subset of R; so it fires, and each of its conditional effects
        fires, only if it does in R, and adds only what it adds there. Take a goal literal
        conjunct g (not `negation`; AdlRuns.goal_conjuncts) missing from R, and p the last
        step that may make it in R' (AdlRuns._goal_producers). If p < f, R' lacks g before
        f (R lacks it everywhere: R only grows), and no step from f on makes it: R' misses
        the goal, and the relaxed test would say no. So the answer is that test's, without
        the run."""
        if self.absent and not self.candidates() >> negation & 1:
            return False
        if self.missing:
            lits = self.lits
            first = lits.first_consumer_after(negation, self.t)
            for last, goal in self.missing:
                if goal != negation:
                    keyed = lits.keyed_producer.get(goal)
                    if keyed:
                        last = max(last, keyed.get(negation, -1))
                    if last < first:
                        return False
        # the greedy run first: it holds only literals the relaxed run holds, so when it
        # reaches the goal the relaxed run does too, and the answer is by_the_runs' either
        # way; most questions left here are yes (miconic p05: 2,000 of 2,700), which the
        # relaxed run could not have settled
        if self.flipped_greedy_reaches(negation):
            return True
        if not self.flipped_relaxed_reaches(negation):
            return False
        return None

    def flipped_relaxed_reaches(self, negation: int) -> bool:
        """Whether the relaxed run from s_t with the fact negated reaches the goal: with
        the other negations the greedy runs taken together missed, when at least BATCH_FROM
        are still to be run (_relaxed_together), else alone (_flipped_relaxed_alone)."""
        return self._relaxed.reaches(negation, self._relaxed_together,
                                     self._flipped_relaxed_alone)

    def _relaxed_together(self, negations: list[int]) -> int | None:
        """The relaxed runs from s_t with each of `negations` negated, all at once, as
        _greedy_together runs the greedy ones: bit q of the result tells whether run q
        reaches the goal. A relaxed run only adds: a step that reads no atom where some run
        differs from the run from s_t fires, with the same effects, in every run as in that
        one (relaxed_before, relaxed_added), so it is skipped and its additions copied to
        every run; one that reads such an atom is evaluated for all the runs at once, its
        effects' conditions over the literals before it. None as for _greedy_together."""
        lits, t, n = self.lits, self.t, self.lits.n
        before, added = self.relaxed_before, self.relaxed_added
        slices, every, differ = _slices(before[0], negations, 2 * len(lits.atoms))
        j = t + 1
        while True:
            k = lits.next_reader(differ, j) if differ else n
            copied = 0
            for i in range(j - t - 1, k - t - 1):
                copied |= added[i]
            if copied:
                for literal in ones(copied):
                    slices[literal] = every
                differ &= ~copied
            if k >= n:
                break
            if not differ:
                j = k
                continue
            if not lits.sliceable(k):
                return None
            step = lits.sliced(k)
            applicable = _holding(every, step.mask, step.nodes, slices, every)
            if applicable:
                fired: list[tuple[int, tuple[int, ...]]] = [(applicable, step.relaxed)]
                for mask, nodes, _, _, made in step.effects:
                    fires = _holding(applicable, mask, nodes, slices, every)
                    if fires:
                        fired.append((fires, made))
                for fires, made in fired:
                    for literal in made:
                        slices[literal] |= fires
            # only the literals a run or the run from s_t adds here change, and with them
            # whether they differ
            changed = set(ones(added[k - t - 1]))
            if applicable:
                for _, made in fired:
                    changed.update(made)
            after = before[k - t]
            for literal in changed:
                if slices[literal] == (every if after >> literal & 1 else 0):
                    differ &= ~(1 << literal)
                else:
                    differ |= 1 << literal
            j = k + 1
        if not differ:
            return every if lits.reaches_goal(before[-1]) else 0
        return _holding(every, *lits.goal_sliced(), slices, every)

    def _flipped_relaxed_alone(self, negation: int) -> bool:
        """The relaxed run from s_t with the fact negated, as the literals it has more
        (`plus`) and fewer (`minus`) than the run from s_t: a step that reads the atom of
        neither does the same in both runs, and only takes from `minus` what it adds. So the
        run goes from one step that reads an atom of either, or makes a literal of `minus`,
        to the next (next_reader, next_producer), and the steps in between are skipped. The
        relaxed test is monotone in the literals, so a step that reads no literal of `minus`
        is applicable if it was in the run from s_t (only its conditional effects are
        evaluated), and one that reads none of `plus` stays inapplicable if it was. Beyond
        that, the precondition of step k over the run from s_t is read once per step k for
        every question of step t: the literals whose removal alone would make it fail
        (critical) and whose addition alone would make it hold (enabling), exactly, so that
        one literal of `minus` outside the first leaves it applicable, and one of `plus`
        outside the second leaves it inapplicable, without evaluating it."""
        lits, t, n = self.lits, self.t, self.lits.n
        before, added, applicable = self.relaxed_before, self.relaxed_added, self.relaxed_applicable
        read_atoms, actions = lits.read_atoms, lits.actions
        plus, minus = 1 << negation, 1 << (negation ^ 1)
        differ = plus | minus
        k = t + 1
        while k < n:
            k = min(lits.next_reader(differ, k), lits.next_producer(minus, k))
            if k >= n:
                break
            i = k - t - 1
            if not read_atoms[k] & differ:
                if minus & added[i]:
                    minus ^= minus & added[i]
                    differ = plus | minus
                    if not differ:
                        break
                k += 1
                continue
            plus ^= plus & before[i]
            literals = (before[i] | plus) & ~minus
            reads = actions[k].reads
            if applicable[i] and (not minus & reads or self._keeps(i, k, minus & reads)):
                if differ & actions[k].conditions:
                    after = literals | lits.relaxed_effects(k, literals)
                else:
                    after = literals | added[i]
            elif not applicable[i] and (not plus & reads or self._bars(i, k, plus & reads)):
                after = literals
            else:
                after = lits.relax(k, literals, negated=True)
            plus, minus = after & ~before[i + 1], before[i + 1] & ~after
            differ = plus | minus
            if not differ:
                break
            k += 1
        return lits.reaches_goal((before[-1] | plus) & ~minus)

    def _keeps(self, i: int, k: int, taken: int) -> bool:
        """Whether step k, applicable over the run from s_t, stays so with the literals
        `taken` removed (False: evaluate it)."""
        return _stays(self._keep_sets, self.lits, i, k, self.relaxed_before[i], taken, True)

    def _bars(self, i: int, k: int, given: int) -> bool:
        """Whether step k, inapplicable over the run from s_t, stays so with the literals
        `given` added (False: evaluate it)."""
        return _stays(self._bar_sets, self.lits, i, k, self.relaxed_before[i], given, False)

    def flipped_greedy_reaches(self, negation: int) -> bool:
        """The greedy run from s_t with the fact negated, as the atoms where its state
        differs from the run from s_t: a step that reads none of them does the same in both
        runs, and makes those it writes equal. When at least BATCH_FROM of the negations
        asked are still to be run, they are run together (_greedy_together)."""
        return self._greedy.reaches(negation, self._greedy_together, self._flipped_greedy_alone)

    def _greedy_together(self, negations: list[int]) -> int | None:
        """The greedy runs from s_t with each of `negations` negated, all at once: bit q of
        the result tells whether run q (negations[q]) reaches the goal.

        The runs' states are held by literal: slices[l] has bit q set when run q holds l.
        As in the run alone, `differ` holds both literals of every atom where some run
        differs from the run from s_t: a step that reads none of them does in every run what
        it does in that one (kept, with its writes, in greedy_before and wrote), so it is
        skipped and its writes are copied; a step that reads one is evaluated for all the
        runs at once (AdlRuns.sliced): its precondition is the & of its literals' slices and
        its formulas', each conditional effect fires where that and its condition's hold,
        and the atoms it may write take their new values, deletes first, then adds, all from
        the state before it. miconic-fulladl p05's stop reads about 2,000 literals: one
        expression over the slices is one evaluation where the run alone made one a run.
        None: a step to evaluate is not compiled so yet, and compiling it does not fit in
        the time left (AdlRuns.sliceable); the runs then go alone."""
        lits, t, n = self.lits, self.t, self.lits.n
        before, wrote = self.greedy_before, self.wrote
        slices, every, differ = _slices(before[0], negations, 2 * len(lits.atoms))
        j = t + 1
        while True:
            k = lits.next_reader(differ, j) if differ else n
            skipped = 0
            for i in range(j - t - 1, k - t - 1):
                skipped |= wrote[i]
            if skipped:
                now = before[k - t - 1]
                for literal in ones(skipped):
                    slices[literal] = every if now >> literal & 1 else 0
                differ &= ~skipped
            if k >= n:
                break
            if not differ:
                j = k
                continue
            if not lits.sliceable(k):
                return None
            step = lits.sliced(k)
            applicable = _holding(every, step.mask, step.nodes, slices, every)
            added: dict[int, int] = {}
            deleted: dict[int, int] = {}
            if applicable:
                for literal in step.pos:
                    added[literal >> 1] = applicable
                for literal in step.neg:
                    deleted[literal >> 1] = applicable
                for mask, nodes, pos, neg, _ in step.effects:
                    fires = _holding(applicable, mask, nodes, slices, every)
                    if fires:
                        for literal in pos:
                            added[literal >> 1] = added.get(literal >> 1, 0) | fires
                        for literal in neg:
                            deleted[literal >> 1] = deleted.get(literal >> 1, 0) | fires
            # only the atoms a run or the run from s_t writes here change, and with them
            # whether they differ
            after = before[k - t]
            for atom in {*added, *deleted, *(literal >> 1 for literal in ones(wrote[k - t - 1]))}:
                true = 2 * atom
                holding = (slices[true] & ~deleted.get(atom, 0)) | added.get(atom, 0)
                slices[true], slices[true + 1] = holding, every & ~holding
                if holding == (every if after >> true & 1 else 0):
                    differ &= ~(3 << true)
                else:
                    differ |= 3 << true
            j = k + 1
        if not differ:
            return every if lits.reaches_goal(before[-1]) else 0
        return _holding(every, *lits.goal_sliced(), slices, every)

    def _flipped_greedy_alone(self, negation: int) -> bool:
        """flipped_greedy_reaches for one negation."""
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
            i = k - t - 1
            state = before[i] ^ differ
            applicable, clear, made = self._greedy_result(i, k, differ, state)
            if applicable:
                state = (state & ~clear) | made
            differ = state ^ before[i + 1]
            j = k + 1

    def _greedy_result(self, i: int, k: int, differ: int, state: int) -> tuple[bool, int, int]:
        """lits.result(k, state), for `state`, which differs from the greedy run from s_t
        before step k in the atoms of `differ`: as in that run (memoised there) when the
        step's applicability cannot differ (its precondition is monotone in the literals: it
        holds with those added, and with one removed that is not critical; it fails with
        those taken away, and with one added that is not enabling, as for the relaxed run)
        and no condition of its effects reads an atom of `differ`."""
        lits = self.lits
        base = self.greedy_before[i]
        action = lits.actions[k]
        reads = action.reads
        known = lits.result(k, base)
        if known[0]:
            taken = base & differ & reads
            if not taken or self._greedy_keeps(i, k, taken):
                return lits.applied(k, state) if differ & action.conditions else known
        else:
            given = differ & ~base & reads
            if not given or self._greedy_bars(i, k, given):
                return known
        return lits.result(k, state, negated=True)

    def _greedy_keeps(self, i: int, k: int, taken: int) -> bool:
        """_keeps for the greedy run from s_t before step k."""
        return _stays(self._greedy_keep_sets, self.lits, i, k, self.greedy_before[i], taken,
                      True)

    def _greedy_bars(self, i: int, k: int, given: int) -> bool:
        """_bars for the greedy run from s_t before step k."""
        return _stays(self._greedy_bar_sets, self.lits, i, k, self.greedy_before[i], given,
                      False)


def _stays(sets: dict[tuple[int, bool], int], lits: AdlRuns, i: int, k: int, base: int,
           changed: int, holds: bool) -> bool:
    """Whether step k's precondition, which holds (`holds`) or fails over `base`, still does
    with the literals `changed` taken away (holds) or added (fails), read from sets worked
    out once per step k of a run and kept in `sets` (AdlRuns.settling)."""
    one = not changed & (changed - 1)
    known = sets.get((i, one))
    if known is None:
        known = sets[(i, one)] = lits.settling(k, base, holds, one)
    return not changed & known


def _first_from(j: int, literals: int, masks: Sequence[int], steps_of: Sequence[list[int]],
                keys: Callable[[int], Iterable[int]]) -> int:
    """The first step from j on whose mask meets `literals` (len(masks): none): a scan of the
    masks when many literals are asked, else the earliest of each key's sorted steps (the
    keys of `literals`, which are not made for a scan: thousands of literals on miconic
    p05, 48 microseconds a call)."""
    n = len(masks)
    if literals.bit_count() > _FEW:
        while j < n and not masks[j] & literals:
            j += 1
        return j
    first = n
    for key in keys(literals):
        steps = steps_of[key]
        i = bisect_left(steps, j)
        if i < len(steps) and steps[i] < first:
            first = steps[i]
    return first

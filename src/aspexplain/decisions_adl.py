"""decisions.py's shortcuts for plans beyond STRIPS (design-adl.md): formulas and conditional
effects. decide_all uses these in place of its STRIPS runs when the task is ADL.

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
- Shared prefixes. The runs with one fact negated run as the runs from s_t until the first
  later step that reads the fact's atom in any precondition, formula or condition (for the
  greedy run: or until a step it runs actually writes the atom, an effect that fired). The
  relaxed run starts there from the run's literals, the fact kept unless no step before can
  add it: a superset of the literals the negated run holds, so refutation stays sound.
- Necessity is switched off: a disjunctive precondition does not need any one literal, and a
  conditional delete may not fire in another subsequence; no step is taken as necessary, and
  each step's superfluousness goes to the relaxed, greedy and ASP tests.
- A step whose droppability the greedy witness shows reads like STRIPS, with the literals a
  step reads (its formulas' literals, its conditions' atoms either way) in place of its
  preconditions.
"""

from __future__ import annotations

from bisect import bisect_right
from dataclasses import dataclass

from aspexplain.decisions import _bits, _Literals
from aspexplain.task import Fact, Formula, Junction, Step, Task

# a compiled formula node: (is_and, mask of its literal parts, its node parts)
_Node = tuple[bool, int, tuple["_Node", ...]]


def _holds(node: _Node, bits: int) -> bool:
    is_and, mask, children = node
    if is_and:
        return bits & mask == mask and all(_holds(c, bits) for c in children)
    return bool(bits & mask) or any(_holds(c, bits) for c in children)


@dataclass(frozen=True)
class _Effect:
    """A conditional effect: its condition (a literal mask and nodes), what it sets."""

    mask: int
    nodes: tuple[_Node, ...]
    pos: int  # the true literals of the atoms it adds
    neg: int  # the false literals of the atoms it deletes


@dataclass(frozen=True)
class _Action:
    mask: int
    nodes: tuple[_Node, ...]
    pos: int
    neg: int
    effects: tuple[_Effect, ...]
    reads: int  # every literal the step reads (conditions' atoms both ways)


class AdlLiterals(_Literals):
    """The task with atoms numbered, its steps compiled to masks and formula nodes."""

    adl = True

    def __init__(self, task: Task) -> None:
        super().__init__(task)
        self.actions = [self._action(s) for s in task.steps]
        self.pre = [self._unbits(a.reads) for a in self.actions]
        goal_literals = list(dict.fromkeys(self.literal_of[f] for f in task.goal_literals()))
        self.goal = tuple(goal_literals)
        self.goal_set = frozenset(goal_literals)
        self.goal_mask = _bits(self.literal_of[f] for f in task.goal)
        self.goal_nodes = tuple(self._node(f) for f in task.goal_formulas)
        # the plan's run, with the conditional effects that fire there (states_backwards)
        self.eff = [tuple(self.literal_of[f] for f in task.made(j)) for j in range(self.n)]
        # per atom: the steps that read it, and the steps that may write it, in plan order
        self.readers: list[list[int]] = [[] for _ in self.atoms]
        self.writers: list[list[int]] = [[] for _ in self.atoms]
        for j, action in enumerate(self.actions):
            for atom in self._atoms_of(action.reads):
                self.readers[atom].append(j)
            written = action.pos | action.neg
            for effect in action.effects:
                written |= effect.pos | effect.neg
            for atom in self._atoms_of(written):
                self.writers[atom].append(j)
        self.goal_atoms = {literal >> 1 for literal in goal_literals}
        # what a step does depends only on the literals it reads: its results, memoised by
        # those literals, serve every run that reaches the step with the same ones
        self._relaxed_adds: list[dict[int, int]] = [{} for _ in self.actions]
        self._results: list[dict[int, tuple[bool, int, int]]] = [{} for _ in self.actions]

    @staticmethod
    def _unbits(bits: int) -> tuple[int, ...]:
        return tuple(i for i in range(bits.bit_length()) if bits >> i & 1)

    def _atoms_of(self, bits: int) -> list[int]:
        return sorted({literal >> 1 for literal in self._unbits(bits)})

    def _node(self, formula: Junction) -> _Node:
        facts = [p for p in formula.parts if isinstance(p, Fact)]
        nodes = tuple(self._node(p) for p in formula.parts if isinstance(p, Junction))
        return formula.kind == "and", _bits(self.literal_of[f] for f in facts), nodes

    def _condition(self, parts: tuple[Formula, ...]) -> tuple[int, tuple[_Node, ...]]:
        mask = _bits(self.literal_of[p] for p in parts if isinstance(p, Fact))
        return mask, tuple(self._node(p) for p in parts if isinstance(p, Junction))

    def _action(self, step: Step) -> _Action:
        index = self.literal_of
        effects = []
        reads = _bits(index[f] for f in step.precondition)
        reads |= _bits(index[f] for f in step.literals() if f not in step.precondition)
        for effect in step.conditional:
            mask, nodes = self._condition(effect.condition)
            effects.append(_Effect(mask, nodes, _bits(index[Fact(a)] for a in effect.add),
                                   _bits(index[Fact(a, False)] for a in effect.delete)))
            both = _bits(i for f in effect.literals() for i in (index[f], index[f] ^ 1))
            reads |= both
        mask = _bits(index[f] for f in step.precondition)
        return _Action(mask, tuple(self._node(f) for f in step.formulas),
                       _bits(index[Fact(a)] for a in step.add),
                       _bits(index[Fact(a, False)] for a in step.delete), tuple(effects), reads)

    # -- the runs --------------------------------------------------------------------------

    def applicable(self, j: int, bits: int) -> bool:
        action = self.actions[j]
        return bits & action.mask == action.mask and all(_holds(n, bits) for n in action.nodes)

    def result(self, j: int, bits: int) -> tuple[bool, int, int]:
        """Whether step j is applicable in state `bits`, and if so the literals it clears and
        sets (deletes first, then adds, with the conditional effects that fire)."""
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
                        and all(_holds(n, bits) for n in effect.nodes)):
                    pos |= effect.pos
                    neg |= effect.neg
            neg &= ~(pos << 1)
            answer = (True, (pos << 1) | (neg >> 1), pos | neg)
        self._results[j][key] = answer
        return answer

    def relax(self, j: int, literals: int) -> int:
        """The relaxed step: the literals after it, if it may fire (else unchanged)."""
        key = literals & self.actions[j].reads
        added = self._relaxed_adds[j].get(key)
        if added is None:
            added = 0
            if self.applicable(j, literals):
                action = self.actions[j]
                added = action.pos | (action.neg & ~(action.pos << 1))
                for effect in action.effects:
                    if (literals & effect.mask == effect.mask
                            and all(_holds(n, literals) for n in effect.nodes)):
                        added |= effect.pos | effect.neg
            self._relaxed_adds[j][key] = added
        return literals | added

    def reaches_goal(self, final: int) -> bool:
        return (final & self.goal_mask == self.goal_mask
                and all(_holds(n, final) for n in self.goal_nodes))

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

    def greedy_reads(self, start: int, first: int) -> tuple[bool, int]:
        """As greedy_reaches, and the start literals the run read before anything overwrote
        them: the literals of the steps it ran, read as `reads` says."""
        state, written, read = start, 0, 0
        for j in range(first, self.n):
            applicable, clear, made = self.result(j, state)
            if applicable:
                read |= self.actions[j].reads & ~written
                state = (state & ~clear) | made
                written |= clear | made
        read |= _bits(self.goal) & ~written
        return self.reaches_goal(state), read

    def first_reader(self, atom: int, t: int) -> int:
        """The first step after t that reads the atom (n: only the goal, n+1: nothing)."""
        readers = self.readers[atom]
        i = bisect_right(readers, t)
        if i < len(readers):
            return readers[i]
        return self.n if atom in self.goal_atoms else self.n + 1


class AdlStep:
    """What the tests need to know about one step t of an ADL task, computed once."""

    def __init__(self, lits: AdlLiterals, bits: int, t: int) -> None:
        self.lits, self.bits, self.t = lits, bits, t
        literals = bits
        self.relaxed_before: list[int] = []
        for j in range(t + 1, lits.n):
            self.relaxed_before.append(literals)
            literals = lits.relax(j, literals)
        self.relaxed = literals
        state = bits
        self.greedy_before: list[int] = []
        self.wrote: list[int] = []
        for j in range(t + 1, lits.n):
            self.greedy_before.append(state)
            applicable, clear, made = lits.result(j, state)
            if applicable:
                state = (state & ~clear) | made
            self.wrote.append(clear | made)
        self.greedy = state
        if not lits.reaches_goal(self.relaxed):
            self.droppable: bool | None = False
        else:
            self.droppable = True if lits.reaches_goal(self.greedy) else None

    def demands(self, negation: int) -> bool | None:
        """Does the fact negation ^ 1, holding before t, demand t? None: search must tell."""
        lits, t = self.lits, self.t
        fact = negation ^ 1
        atom = fact >> 1
        first = min(lits.first_reader(atom, t), lits.n)
        # relaxed, from the first reader; the fact stays unless nothing before can add it
        literals = self.relaxed_before[first - t - 1] if first < lits.n else self.relaxed
        writers = lits.writers[atom]
        after = bisect_right(writers, t)
        if after == len(writers) or writers[after] >= first:
            literals &= ~(1 << fact)
        literals |= 1 << negation
        if not lits.reaches_goal(lits.relaxed_final(literals, first)):
            return False
        # greedy: equal to the run from s_t once a step it runs writes the atom
        atom_bits = 3 << (2 * atom)
        for j in writers[bisect_right(writers, t):]:
            if j >= first:
                break
            if self.wrote[j - t - 1] & atom_bits:
                return True if lits.reaches_goal(self.greedy) else None
        state = self.greedy_before[first - t - 1] if first < lits.n else self.greedy
        state = (state & ~(1 << fact)) | 1 << negation
        if lits.greedy_reaches(state, first):
            return True
        return None

"""The ground planning task that everything after parsing works on: atoms, facts, steps, states.

These are plain frozen values; nothing here knows about PDDL syntax or about clingo. Beyond
STRIPS (design-adl.md), a step may have precondition formulas (and/or trees over facts, in
negation normal form) and conditional effects, and the goal may have formulas.
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import cached_property
from typing import TYPE_CHECKING, NamedTuple

if TYPE_CHECKING:  # decimal is imported where a number is read or summed
    from decimal import Decimal


class Atom(NamedTuple):
    """A ground atom, names in their canonical (declared) spelling: `(inFridge coke)`."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"


class Fact(NamedTuple):
    """An atom or its negation: `(inFridge coke)` or `(not (inFridge coke))`."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"(not {self.atom})"

    def negated(self) -> Fact:
        return Fact(self.atom, not self.positive)

    def holds_in(self, state: frozenset[Atom] | set[Atom]) -> bool:
        return (self.atom in state) == self.positive


class Junction(NamedTuple):
    """An `and` or `or` of formulas, in negation normal form, ground and free of constants.

    `quantified` marks one that a quantifier expanded (its parts are the instances), so that
    a message can name the first false instance of a `forall`.
    """

    kind: str  # "and" or "or"
    parts: tuple[Formula, ...]
    quantified: bool = False

    # `quantified` is not compared: it says how the junction was written, not what it means
    def __eq__(self, other: object) -> bool:
        return isinstance(other, Junction) and self[:2] == other[:2]

    def __ne__(self, other: object) -> bool:
        return not self == other

    def __hash__(self) -> int:
        return hash(self[:2])

    def __str__(self) -> str:
        return "(" + " ".join((self.kind, *(str(p) for p in self.parts))) + ")"

    def holds_in(self, state: frozenset[Atom] | set[Atom]) -> bool:
        if self.kind == "and":
            return all(p.holds_in(state) for p in self.parts)
        return any(p.holds_in(state) for p in self.parts)

    def support(self, state: frozenset[Atom] | set[Atom]) -> Iterable[Fact]:
        """The literals that make this formula true in `state` (design-adl 3): every part of
        an `and`, every true part of an `or`. Only for a formula that holds."""
        for part in self.parts:
            if isinstance(part, Fact):
                if self.kind == "and" or part.holds_in(state):
                    yield part
            elif self.kind == "and" or part.holds_in(state):
                yield from part.support(state)

    def literals(self) -> Iterable[Fact]:
        """Every literal in the formula, in order, with repeats."""
        for part in self.parts:
            if isinstance(part, Fact):
                yield part
            else:
                yield from part.literals()


Formula = Fact | Junction
FALSE = Junction("or", ())  # only ever a whole precondition, a step that can never run


def why_false(formula: Formula, state: frozenset[Atom] | set[Atom]) -> list[str]:
    """The parts of a false formula that fail, as VAL names them: each false fact of an
    `and`, the first false instance of a `forall`, and a whole `or` (every disjunct false)."""
    if isinstance(formula, Fact):
        return [] if formula.holds_in(state) else [str(formula)]
    if formula.holds_in(state):
        return []
    if formula.kind == "or":
        return [str(formula)]
    failing = [part for part in formula.parts if not part.holds_in(state)]
    if formula.quantified:
        failing = failing[:1]
    return [text for part in failing for text in why_false(part, state)]


def _support(formulas: Iterable[Formula], state: frozenset[Atom] | set[Atom]) -> Iterable[Fact]:
    for formula in formulas:
        if isinstance(formula, Fact):
            yield formula
        else:
            yield from formula.support(state)


def _literals(formulas: Iterable[Formula]) -> Iterable[Fact]:
    for formula in formulas:
        if isinstance(formula, Fact):
            yield formula
        else:
            yield from formula.literals()


class Conditional(NamedTuple):
    """`(when condition add... (not delete)...)`, ground: the condition is a conjunction of
    facts and formulas (never empty: an unconditional effect is a plain one)."""

    condition: tuple[Formula, ...]
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]

    def fires_in(self, state: frozenset[Atom] | set[Atom]) -> bool:
        return all(part.holds_in(state) for part in self.condition)

    def literals(self) -> Iterable[Fact]:
        return _literals(self.condition)


class Snap(NamedTuple):
    """A timed part of a durative step (design-temporal.md): its conditions (facts, formulas,
    and equalities false whatever the state) and, at start and at end, its effects. A
    durative step's start snap is the step's own fields; its invariant and end are these."""

    precondition: tuple[Fact, ...] = ()
    formulas: tuple[Junction, ...] = ()
    add: tuple[Atom, ...] = ()
    delete: tuple[Atom, ...] = ()
    failed_equalities: tuple[str, ...] = ()

    def holds_in(self, state: frozenset[Atom] | set[Atom]) -> bool:
        return (not self.failed_equalities and all(f.holds_in(state) for f in self.precondition)
                and all(f.holds_in(state) for f in self.formulas))

    def effects(self) -> tuple[Fact, ...]:
        added = set(self.add)
        return tuple(Fact(a) for a in self.add) + tuple(
            Fact(a, False) for a in self.delete if a not in added)

    def uses(self, state: frozenset[Atom] | set[Atom]) -> tuple[Fact, ...]:
        if not self.formulas:
            return self.precondition
        return tuple(dict.fromkeys((*self.precondition, *_support(self.formulas, state))))

    def literals(self) -> Iterable[Fact]:
        yield from self.precondition
        yield from _literals(self.formulas)


class Step(NamedTuple):
    """Step `index` of the plan, its action grounded: precondition facts, add and delete atoms.

    `line` is the plan file line the step came from (0 when unknown), for error messages.
    In a temporal plan (design-temporal.md) `time` is when it starts; a durative step has a
    `duration`, an `invariant` (over all) and an `end` snap, and its precondition, formulas,
    adds and deletes are those of its start.
    """

    index: int  # type: ignore[assignment]  # the step number; it shadows tuple.index
    action: str
    args: tuple[str, ...]
    precondition: tuple[Fact, ...]
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]
    line: int = 0
    failed_equalities: tuple[str, ...] = ()
    # beyond STRIPS: precondition conjuncts that are and/or formulas, and conditional effects
    formulas: tuple[Junction, ...] = ()
    conditional: tuple[Conditional, ...] = ()
    time: Decimal | None = None
    duration: Decimal | None = None
    invariant: Snap | None = None
    end: Snap | None = None
    # under a cost metric (`:action-costs`, `(:metric minimize (total-cost))`), what doing the
    # step costs (0 for an action without a cost effect); None without a metric, where each
    # step counts 1. The explanation's links ignore it: it is for the planner and whynot.
    cost: Decimal | None = None

    def __str__(self) -> str:
        return "(" + " ".join((self.action, *self.args)) + ")"

    @property
    def start(self) -> Snap:
        """The start snap (an instantaneous step's only one) as a Snap."""
        return Snap(self.precondition, self.formulas, self.add, self.delete,
                    self.failed_equalities)

    @property
    def finish(self) -> Decimal | None:
        """When a durative step ends (its start time, for an instantaneous one)."""
        if self.time is None:
            return None
        return self.time + (self.duration or 0)

    def applicable(self, state: frozenset[Atom]) -> bool:
        return (not self.failed_equalities and all(f.holds_in(state) for f in self.precondition)
                and all(f.holds_in(state) for f in self.formulas))

    def apply(self, state: frozenset[Atom]) -> frozenset[Atom]:
        """Delete effects first, then add effects: an atom both deleted and added ends true.
        Conditional effects fire by `state`, the state the step is applied to."""
        if not self.conditional:
            return (state - frozenset(self.delete)) | frozenset(self.add)
        fired = [c for c in self.conditional if c.fires_in(state)]
        delete = {*self.delete, *(a for c in fired for a in c.delete)}
        add = {*self.add, *(a for c in fired for a in c.add)}
        return (state - delete) | add

    def effects_in(self, state: frozenset[Atom] | set[Atom]) -> tuple[Fact, ...]:
        """The facts that hold after this step when it is applied to `state`, whatever held
        before: effects() and those of the conditional effects that fire."""
        if not self.conditional:
            return self.effects()
        fired = [c for c in self.conditional if c.fires_in(state)]
        add = tuple(dict.fromkeys((*self.add, *(a for c in fired for a in c.add))))
        added = set(add)
        delete = dict.fromkeys((*self.delete, *(a for c in fired for a in c.delete)))
        return tuple(Fact(a) for a in add) + tuple(Fact(a, False) for a in delete
                                                   if a not in added)

    def uses(self, state: frozenset[Atom] | set[Atom]) -> tuple[Fact, ...]:
        """The facts step uses when it reads `state` (design-adl 3): the support of its
        precondition and of the conditions of the effects that fire. STRIPS: the
        precondition."""
        if not self.formulas and not self.conditional:
            return self.precondition
        used = [*self.precondition, *_support(self.formulas, state)]
        for effect in self.conditional:
            if effect.fires_in(state):
                used += _support(effect.condition, state)
        return tuple(dict.fromkeys(used))

    def literals(self) -> Iterable[Fact]:
        """Every literal the step's precondition and conditions mention."""
        yield from self.precondition
        yield from _literals(self.formulas)
        for effect in self.conditional:
            yield from effect.literals()
        for snap in (self.invariant, self.end):
            if snap is not None:
                yield from snap.literals()

    def effects(self) -> tuple[Fact, ...]:
        """The facts that hold after this step whatever held before."""
        added = set(self.add)
        return tuple(Fact(a) for a in self.add) + tuple(
            Fact(a, False) for a in self.delete if a not in added
        )


def plan_cost(steps: Iterable[Step]) -> Decimal:
    """What the steps cost in all: their costs under a cost metric, else 1 each."""
    from decimal import Decimal

    return sum((Decimal(1) if s.cost is None else s.cost for s in steps), Decimal(0))


class _TaskFields(NamedTuple):
    init: frozenset[Atom]
    goal: tuple[Fact, ...]
    steps: tuple[Step, ...]
    atoms: tuple[Atom, ...] = ()
    goal_formulas: tuple[Junction, ...] = ()


class Task(_TaskFields):
    """Initial state (closed world), goal facts, and the plan's ground steps.

    A named tuple of those, as every value here, with a __dict__ beside it for what it caches
    (a subclass without __slots__): `_replace` makes a new task, with nothing cached.
    """

    @staticmethod
    def build(init: Iterable[Atom], goal: Iterable[Fact], steps: Iterable[Step],
              goal_formulas: Iterable[Junction] = ()) -> Task:
        """Make a task whose fact universe is every atom in init, goal, or a step (design 2)."""
        # the universe in the order atoms come (init in file order), each hashed once: files
        # list facts in long sorted runs, which makes the sort below close to linear
        universe = dict.fromkeys(init)
        init = frozenset(universe)  # from a dict, the hashes are reused
        goal = tuple(dict.fromkeys(goal))
        goal_formulas = tuple(dict.fromkeys(goal_formulas))
        steps = tuple(steps)
        universe.update(dict.fromkeys(f.atom for f in goal))
        universe.update(dict.fromkeys(f.atom for f in _literals(goal_formulas)))
        for step in steps:
            universe.update(dict.fromkeys(f.atom for f in step.literals()))
            universe.update(dict.fromkeys(step.add))
            universe.update(dict.fromkeys(step.delete))
            for effect in step.conditional:
                universe.update(dict.fromkeys(effect.add))
                universe.update(dict.fromkeys(effect.delete))
            if step.end is not None:
                universe.update(dict.fromkeys(step.end.add))
                universe.update(dict.fromkeys(step.end.delete))
        # atoms compare as the tuples they are, in C: no Python call per comparison
        return Task(init, goal, steps, tuple(sorted(universe)), goal_formulas)

    @property
    def temporal(self) -> bool:
        """Whether the plan is temporal (design-temporal.md): its steps have times."""
        return any(s.time is not None for s in self.steps)

    @property
    def adl(self) -> bool:
        """Whether anything goes beyond STRIPS: formulas or conditional effects."""
        return bool(self.goal_formulas) or any(s.formulas or s.conditional for s in self.steps)

    def goal_holds(self, state: frozenset[Atom] | set[Atom]) -> bool:
        return (all(f.holds_in(state) for f in self.goal)
                and all(f.holds_in(state) for f in self.goal_formulas))

    def goal_uses(self, state: frozenset[Atom] | set[Atom]) -> tuple[Fact, ...]:
        """The facts the goal uses in the final state `state`: the support of the goal."""
        if not self.goal_formulas:
            return self.goal
        return tuple(dict.fromkeys((*self.goal, *_support(self.goal_formulas, state))))

    def goal_literals(self) -> Iterable[Fact]:
        yield from self.goal
        yield from _literals(self.goal_formulas)

    @cached_property
    def changed_atoms(self) -> frozenset[Atom]:
        """The atoms some step of the plan can change: those in an effect of a step, its
        conditional effects (fired or not) and its end. The others are *static*: they hold
        (or not) from Init to the goal whatever the plan does (types, connections)."""
        changed: set[Atom] = set()
        for step in self.steps:
            changed.update(step.add, step.delete)
            for effect in step.conditional:
                changed.update(effect.add, effect.delete)
            if step.end is not None:
                changed.update(step.end.add, step.end.delete)
        return frozenset(changed)

    def static(self, fact: Fact) -> bool:
        """Whether no step of the plan can change `fact` (see changed_atoms)."""
        return fact.atom not in self.changed_atoms

    def made(self, index: int) -> tuple[Fact, ...]:
        """The facts step `index` makes in the plan's run: its effects, with the conditional
        ones that fire there (design-adl 4: the producers)."""
        step = self.steps[index]
        if step.end is not None:
            return tuple(dict.fromkeys((*step.effects(), *step.end.effects())))
        if not step.conditional:
            return step.effects()
        return self._fired_effects[index]

    @cached_property
    def _fired_effects(self) -> dict[int, tuple[Fact, ...]]:
        """made() of the steps with conditional effects, from one run of the plan."""
        fired: dict[int, tuple[Fact, ...]] = {}
        state = self.init
        for step in self.steps:
            if step.conditional:
                fired[step.index] = step.effects_in(state)
            state = step.apply(state)
        return fired

    def states(self) -> list[frozenset[Atom]]:
        """s_0 .. s_n of the plan as given, applying every step whether applicable or not."""
        states = [self.init]
        for step in self.steps:
            states.append(step.apply(states[-1]))
        return states

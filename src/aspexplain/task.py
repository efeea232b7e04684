"""The ground planning task that everything after parsing works on: atoms, facts, steps, states.

These are plain frozen values; nothing here knows about PDDL syntax or about clingo.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field


@dataclass(frozen=True, order=True, slots=True)  # slots: a large problem has millions
class Atom:
    """A ground atom, names in their canonical (declared) spelling: `(inFridge coke)`."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return "(" + " ".join((self.predicate, *self.args)) + ")"


@dataclass(frozen=True, order=True)
class Fact:
    """An atom or its negation: `(inFridge coke)` or `(not (inFridge coke))`."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"(not {self.atom})"

    def negated(self) -> Fact:
        return Fact(self.atom, not self.positive)

    def holds_in(self, state: frozenset[Atom]) -> bool:
        return (self.atom in state) == self.positive


@dataclass(frozen=True)
class Step:
    """Step `index` of the plan, its action grounded: precondition facts, add and delete atoms.

    `line` is the plan file line the step came from (0 when unknown), for error messages.
    """

    index: int
    action: str
    args: tuple[str, ...]
    precondition: tuple[Fact, ...]
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]
    line: int = 0
    failed_equalities: tuple[str, ...] = ()

    def __str__(self) -> str:
        return "(" + " ".join((self.action, *self.args)) + ")"

    def applicable(self, state: frozenset[Atom]) -> bool:
        return not self.failed_equalities and all(f.holds_in(state) for f in self.precondition)

    def apply(self, state: frozenset[Atom]) -> frozenset[Atom]:
        """Delete effects first, then add effects: an atom both deleted and added ends true."""
        return (state - frozenset(self.delete)) | frozenset(self.add)

    def effects(self) -> tuple[Fact, ...]:
        """The facts that hold after this step whatever held before."""
        added = set(self.add)
        return tuple(Fact(a) for a in self.add) + tuple(
            Fact(a, False) for a in self.delete if a not in added
        )


@dataclass(frozen=True)
class Task:
    """Initial state (closed world), goal facts, and the plan's ground steps."""

    init: frozenset[Atom]
    goal: tuple[Fact, ...]
    steps: tuple[Step, ...]
    atoms: tuple[Atom, ...] = field(default=())

    @staticmethod
    def build(init: Iterable[Atom], goal: Iterable[Fact], steps: Iterable[Step]) -> Task:
        """Make a task whose fact universe is every atom in init, goal, or a step (design 2)."""
        # the universe in the order atoms come (init in file order), each hashed once: files
        # list facts in long sorted runs, which makes the sort below close to linear
        universe = dict.fromkeys(init)
        init = frozenset(universe)  # from a dict, the hashes are reused
        goal = tuple(dict.fromkeys(goal))
        steps = tuple(steps)
        universe.update(dict.fromkeys(f.atom for f in goal))
        for step in steps:
            universe.update(dict.fromkeys(f.atom for f in step.precondition))
            universe.update(dict.fromkeys(step.add))
            universe.update(dict.fromkeys(step.delete))
        # by Atom's fields as plain tuples: Atom's own __lt__ costs a Python call per comparison,
        # seconds on a problem of a million facts
        return Task(init, goal, steps,
                    tuple(sorted(universe, key=lambda atom: (atom.predicate, atom.args))))

    def states(self) -> list[frozenset[Atom]]:
        """s_0 .. s_n of the plan as given, applying every step whether applicable or not."""
        states = [self.init]
        for step in self.steps:
            states.append(step.apply(states[-1]))
        return states

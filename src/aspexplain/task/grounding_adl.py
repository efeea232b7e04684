"""Ground the ADL parts of a plan step and of the goal (design-adl.md section 1).

Quantifiers are expanded over the objects and constants of their types, formulas are put in
negation normal form (`imply` rewritten, `not` pushed to the literals), equalities are
evaluated, and the constants true and false they leave are propagated away: a formula comes
out as True, False, a Fact, or a Junction with no constant inside.

Expansion is the one part of reading whose cost is not bounded by the input's size: three
nested quantifiers over 100 objects are a million instances. So before a step is grounded its
expansion is bounded (`expansion_size`: the ground literals it would make before simplifying,
also the measure of the work), and one beyond MAX_GROUND_LITERALS is refused, naming its
formula; below that, expanding polls the deadline (`--timeout`) as it goes.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from itertools import product
from math import prod

from aspexplain.deadline import Deadline
from aspexplain.errors import UnsupportedError
from aspexplain.pddl.model import (
    Condition,
    Domain,
    EffectTemplate,
    FormulaTemplate,
    LiteralTemplate,
    TypedName,
)
from aspexplain.task.model import Atom, Conditional, Fact, Formula, Junction

Ground = Formula | bool
# (predicate, lower-case arguments) -> the atom in canonical spelling
AtomNamer = Callable[[str, tuple[str, ...]], Atom]

# the ground literals (before simplification) one step's formulas and effects, or the goal's
# formulas, may expand to: a million is about 2 GB of memory and a minute of work through
# the whole explanation, far beyond any real domain (the IPC ADL domains stay below 10,000)
MAX_GROUND_LITERALS = 1_000_000


def junction(kind: str, parts: list[Ground], quantified: bool = False) -> Ground:
    """`and`/`or` of the parts, constants propagated, plain nested ones of the same kind
    flattened, repeats dropped; a single part is itself."""
    absorbing = kind == "or"  # true absorbs an or, false an and
    kept: list[Formula] = []
    for part in parts:
        if isinstance(part, bool):
            if part == absorbing:
                return absorbing
            continue
        if (isinstance(part, Junction) and part.kind == kind and not part.quantified
                and not quantified):
            kept.extend(part.parts)
        else:
            kept.append(part)
    unique = list(dict.fromkeys(kept))
    if not unique:
        return not absorbing
    if len(unique) == 1:
        return unique[0]
    return Junction(kind, tuple(unique), quantified)


class FormulaGrounder:
    """Grounds formulas and effects against one problem's objects."""

    def __init__(self, domain: Domain, objects: dict[str, TypedName], atom: AtomNamer,
                 deadline: Deadline | None = None) -> None:
        self.domain = domain
        self.objects = objects
        self.atom = atom
        self._of_type: dict[tuple[str, ...], list[str]] = {}
        self.deadline = deadline or Deadline(None)
        self.doing = "grounding"  # what is being grounded, for the time limit's message

    def of_type(self, types: tuple[str, ...]) -> list[str]:
        """The objects and constants (lower-case keys) of any of `types`, with subtypes."""
        if types not in self._of_type:
            self._of_type[types] = [
                key for key, entry in self.objects.items()
                if any(self.domain.is_subtype(have, want) for have in entry.types
                       for want in types)]
        return self._of_type[types]

    def bindings(self, variables: tuple[TypedName, ...],
                 binding: dict[str, str]) -> Iterator[dict[str, str]]:
        names = [v.name.text.lower() for v in variables]
        poll, doing = self.deadline.poll, self._doing
        for values in product(*(self.of_type(v.types) for v in variables)):
            poll(1, doing)
            yield {**binding, **dict(zip(names, values, strict=True))}

    def _doing(self) -> str:
        return self.doing

    def instances(self, variables: tuple[TypedName, ...]) -> int:
        """How many bindings a quantifier over `variables` has."""
        return prod(len(self.of_type(v.types)) for v in variables)

    def expansion_size(self, template: Condition | EffectTemplate) -> int:
        """The ground literals a formula or a when/forall effect expands to before its
        constants are propagated: a bound on the result, and the measure of the work."""
        if isinstance(template, LiteralTemplate):
            return 1
        if isinstance(template, EffectTemplate):
            inner = (sum(self.expansion_size(c) for c in template.condition)
                     + len(template.add) + len(template.delete)
                     + sum(self.expansion_size(n) for n in template.nested))
            return self.instances(template.variables) * inner
        inner = sum(self.expansion_size(p) for p in template.parts)
        return self.instances(template.variables) * inner if template.variables else inner

    def refuse_blow_up(self, templates: tuple[FormulaTemplate | EffectTemplate, ...],
                       whose: str) -> None:
        """Refuse (one line naming the largest formula) what would expand to more than
        MAX_GROUND_LITERALS ground literals: it would take gigabytes, not an explanation."""
        sizes = [self.expansion_size(t) for t in templates]
        if sum(sizes) <= MAX_GROUND_LITERALS:
            return
        largest = max(range(len(sizes)), key=sizes.__getitem__)
        kind = "effect" if isinstance(templates[largest], EffectTemplate) else "formula"
        total = sum(sizes)
        rest = f" ({total:,} with its other formulas and effects)" if total > sizes[largest] else ""
        raise UnsupportedError(
            f"{whose}: this {kind} would expand to {sizes[largest]:,} ground literals over the "
            f"problem's objects{rest}, over the limit of {MAX_GROUND_LITERALS:,}",
            templates[largest].location)

    def formula(self, template: Condition, binding: dict[str, str],
                positive: bool = True) -> Ground:
        """The ground formula in negation normal form (of its negation when not `positive`)."""
        if isinstance(template, LiteralTemplate):
            args = tuple(binding.get(t, t) for t in template.atom.terms)
            value = template.positive == positive
            if template.atom.predicate == "=":
                return (args[0] == args[1]) == value
            return Fact(self.atom(template.atom.predicate, args), value)
        op = template.op
        if op == "not":
            return self.formula(template.parts[0], binding, not positive)
        if op == "imply":
            condition, then = template.parts
            parts = [self.formula(condition, binding, False), self.formula(then, binding)]
            if positive:
                return junction("or", parts)
            return junction("and", [self.formula(condition, binding),
                                    self.formula(then, binding, False)])
        if op in ("and", "or"):
            kind = op if positive else ("or" if op == "and" else "and")
            return junction(kind, [self.formula(p, binding, positive) for p in template.parts])
        kind = "and" if (op == "forall") == positive else "or"
        absorbing = kind == "or"
        instances = []
        for inner in self.bindings(template.variables, binding):
            instance = self.formula(template.parts[0], inner, positive)
            if isinstance(instance, bool) and instance == absorbing:
                return absorbing  # the rest cannot change it: not expanded
            instances.append(instance)
        return junction(kind, instances, quantified=True)

    def conjuncts(self, templates: tuple[Condition, ...] | list[FormulaTemplate],
                  binding: dict[str, str]) -> list[Formula] | None:
        """A conjunction's ground parts (None: it is false), plain `and`s opened up."""
        parts: list[Formula] = []
        for template in templates:
            ground = self.formula(template, binding)
            if ground is False:
                return None
            if ground is True:
                continue
            if isinstance(ground, Junction) and ground.kind == "and" and not ground.quantified:
                parts.extend(ground.parts)
            else:
                parts.append(ground)
        return list(dict.fromkeys(parts))

    def effects(self, effect: EffectTemplate, binding: dict[str, str],
                condition: tuple[Formula, ...] = ()
                ) -> Iterator[tuple[tuple[Formula, ...], list[Atom], list[Atom]]]:
        """(condition, adds, deletes) for each ground instance of a when/forall effect; an
        instance whose condition is false is left out, an empty condition is unconditional."""
        for inner in self.bindings(effect.variables, binding):
            own = self.conjuncts(effect.condition, inner)
            if own is None:
                continue
            whole = tuple(dict.fromkeys((*condition, *own)))
            add = [self.atom(a.predicate, tuple(inner.get(t, t) for t in a.terms))
                   for a in effect.add]
            delete = [self.atom(a.predicate, tuple(inner.get(t, t) for t in a.terms))
                      for a in effect.delete]
            yield whole, add, delete
            for nested in effect.nested:
                yield from self.effects(nested, inner, whole)


def split(parts: list[Formula]) -> tuple[list[Fact], list[Junction]]:
    """A conjunction's facts and its formulas."""
    facts = [p for p in parts if isinstance(p, Fact)]
    return facts, [p for p in parts if isinstance(p, Junction)]


def ground_effects(grounder: FormulaGrounder, effects: tuple[EffectTemplate, ...],
                   binding: dict[str, str]
                   ) -> tuple[list[Atom], list[Atom], list[Conditional]]:
    """The unconditional adds and deletes, and the conditional effects, of a step."""
    add: list[Atom] = []
    delete: list[Atom] = []
    conditional: list[Conditional] = []
    for effect in effects:
        for condition, adds, deletes in grounder.effects(effect, binding):
            if not condition:
                add += adds
                delete += deletes
            elif adds or deletes:
                conditional.append(Conditional(condition, tuple(dict.fromkeys(adds)),
                                               tuple(dict.fromkeys(deletes))))
    return add, delete, list(dict.fromkeys(conditional))

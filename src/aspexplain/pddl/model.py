"""What the PDDL reader produces: domains and problems as templates, names lower-cased as keys.

Kept apart from the reader so that grounding, lexicons and the reader's modules share one model.
"""

from __future__ import annotations

from typing import NamedTuple

from aspexplain.errors import Location

ROOT_TYPE = "object"
TOTAL_COST = "total-cost"


class Name(NamedTuple):
    """A declared name: canonical spelling and where it was declared."""

    text: str
    location: Location


class TypedName(NamedTuple):
    """A parameter, constant or object with the types it may have (`either` gives several)."""

    name: Name
    types: tuple[str, ...]


class AtomTemplate(NamedTuple):
    """`(pred t1 .. tk)` where each term is a `?variable` or a constant name, lower-cased."""

    predicate: str
    terms: tuple[str, ...]
    location: Location
    # each term as written and where: a name declared nowhere is reported, and then used,
    # with the spelling and place of its first use (fixed by `location`, so comparing it too
    # changes no comparison)
    written: tuple[Name, ...] = ()


class LiteralTemplate(NamedTuple):
    """An atom template or its negation; predicate '=' is equality."""

    atom: AtomTemplate
    positive: bool


class FormulaTemplate(NamedTuple):
    """A condition beyond a literal (ADL): `op` is and, or, not, imply, exists or forall;
    `parts` are literals and formulas; a quantifier binds `variables` over `parts[0]`."""

    op: str
    parts: tuple[LiteralTemplate | FormulaTemplate, ...]
    location: Location
    variables: tuple[TypedName, ...] = ()


Condition = LiteralTemplate | FormulaTemplate


class EffectTemplate(NamedTuple):
    """A `forall` effect (with `variables`) or a `when` (with a `condition`, a conjunction),
    or both nested: the plain effects `add` and `delete` and the `nested` ones happen for
    each binding of the variables, when the condition holds."""

    location: Location
    variables: tuple[TypedName, ...] = ()
    condition: tuple[Condition, ...] = ()
    add: tuple[AtomTemplate, ...] = ()
    delete: tuple[AtomTemplate, ...] = ()
    nested: tuple[EffectTemplate, ...] = ()


class Predicate(NamedTuple):
    name: Name
    parameters: tuple[TypedName, ...]


class Action(NamedTuple):
    name: Name
    parameters: tuple[TypedName, ...]
    precondition: tuple[LiteralTemplate, ...]
    add: tuple[AtomTemplate, ...]
    delete: tuple[AtomTemplate, ...]
    # beyond STRIPS: precondition conjuncts that are formulas, and when/forall effects
    formulas: tuple[FormulaTemplate, ...] = ()
    effects: tuple[EffectTemplate, ...] = ()


class Domain(NamedTuple):
    name: str
    file: str
    requirements: frozenset[str]
    types: dict[str, tuple[str, ...]]
    type_names: dict[str, str]
    constants: dict[str, TypedName]
    predicates: dict[str, Predicate]
    actions: dict[str, Action]
    # names the actions use as constants without declaring them, with their first use: a
    # liberty some files take, settled by the problem (see parse_problem)
    undeclared_constants: dict[str, Name]
    # whether the domain has a :functions section: numeric facts in :init need one (or
    # :action-costs) to mean anything
    declares_functions: bool = False
    # whether the domain has a :requirements section (without one, one warning covers every
    # feature), and the undeclared features its warnings named, so the problem does not repeat
    requirements_given: bool = True
    warned_features: frozenset[str] = frozenset()

    def is_subtype(self, sub: str, sup: str) -> bool:
        """Whether type `sub` is `sup` or below it (lower-case names)."""
        seen: set[str] = set()
        todo = [sub]
        while todo:
            current = todo.pop()
            if current == sup or sup == ROOT_TYPE:
                return True
            if current in seen:
                continue
            seen.add(current)
            todo.extend(self.types.get(current, ()))
        return False


class GroundLiteral(NamedTuple):
    """A ground literal of the problem (init or goal), names lower-cased."""

    predicate: str
    args: tuple[str, ...]
    positive: bool
    location: Location


class Problem(NamedTuple):
    name: str
    file: str
    domain_name: str
    objects: dict[str, TypedName]
    init: tuple[GroundLiteral, ...]
    goal: tuple[GroundLiteral, ...]
    goal_formulas: tuple[FormulaTemplate, ...] = ()

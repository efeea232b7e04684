"""What the PDDL reader produces: domains and problems as templates, names lower-cased as keys.

Kept apart from the reader so that grounding, lexicons and the reader's modules share one model.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple, TypeAlias

from aspexplain.errors import Location

if TYPE_CHECKING:  # decimal is imported where numbers are read (forms.read_number): a
    # STRIPS task without costs is read without it (issue 24's start-up figure)
    from decimal import Decimal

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


class Snap(NamedTuple):
    """One timed part of a durative action (design-temporal.md 1): the conditions `at start`
    (or `over all`, or `at end`) and the effects at that time; an instantaneous action's
    precondition and effect have the same shape."""

    precondition: tuple[LiteralTemplate, ...] = ()
    formulas: tuple[FormulaTemplate, ...] = ()
    add: tuple[AtomTemplate, ...] = ()
    delete: tuple[AtomTemplate, ...] = ()
    effects: tuple[EffectTemplate, ...] = ()  # forall effects


class FunctionTerm(NamedTuple):
    """`(f a ?x)` in a duration: a static function whose values :init gives."""

    name: str
    terms: tuple[str, ...]
    location: Location


class Arithmetic(NamedTuple):
    """`(+ X Y)`, `(- X Y)`, `(- X)`, `(* X Y)`, `(/ X Y)` in a duration."""

    op: str
    parts: tuple[DurationTerm, ...]
    location: Location


DurationTerm: TypeAlias = "Decimal | FunctionTerm | Arithmetic"


class DurationBound(NamedTuple):
    """`(= ?duration X)`, `(<= ?duration X)` or `(>= ?duration X)`."""

    relation: str
    term: DurationTerm
    location: Location


class Durative(NamedTuple):
    """What makes an action durative: its duration constraint and its three timed parts."""

    duration: tuple[DurationBound, ...]
    start: Snap
    invariant: Snap  # conditions only
    end: Snap


class Action(NamedTuple):
    name: Name
    parameters: tuple[TypedName, ...]
    precondition: tuple[LiteralTemplate, ...]
    add: tuple[AtomTemplate, ...]
    delete: tuple[AtomTemplate, ...]
    # beyond STRIPS: precondition conjuncts that are formulas, and when/forall effects
    formulas: tuple[FormulaTemplate, ...] = ()
    effects: tuple[EffectTemplate, ...] = ()
    # a durative action (design-temporal.md): the fields above are empty, its parts are here
    durative: Durative | None = None
    # :action-costs: the amounts of its `(increase (total-cost) X)` effects, each a number or
    # a static function `(f ?x c)` (their sum is the action's cost, under a cost metric)
    cost: tuple[Decimal | FunctionTerm, ...] = ()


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
    # the functions :functions declares, by lower-case name, with their arity (durations)
    functions: dict[str, tuple[Name, int]] = {}  # noqa: RUF012  (a NamedTuple's default)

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
    # the values :init gives functions, `(= (f a b) 10)`, keyed by (name, args), lower case
    numbers: dict[tuple[str, tuple[str, ...]], Decimal] = {}  # noqa: RUF012
    # `(:metric minimize (total-cost))`: plans are compared by the sum of their actions' costs
    # (without it, as Fast Downward does, every action costs 1)
    metric: bool = False
    # any other metric, as written (`maximize (total-cost)`, `minimize (total-time)`) with its
    # place: no part of the explanation, and not what the planner optimizes (it is said so)
    other_metric: str = ""

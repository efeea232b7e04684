"""Read PDDL 2.1 durative actions (design-temporal.md section 1) into templates.

A `:durative-action` has a `:duration` constraint, a `:condition` of `at start`, `over all`
and `at end` parts, and an `:effect` of `at start` and `at end` parts (and `forall`s over
them). Each timed part is read by the readers of instantaneous actions (forms.read_condition,
forms.read_effect), so its formulas are those of design-adl.md. What PDDL 2.1 has beyond that
is refused by name where it stands: conditional effects inside a durative action, changing
numeric fluents (`increase`, `decrease`, `assign`), continuous effects (`#t`), and duration
constraints other than `=`, `<=` and `>=` on `?duration`.
"""

from __future__ import annotations

from aspexplain.errors import PDDLSyntaxError, UnsupportedError
from aspexplain.pddl.forms import (
    conjuncts,
    expect_list,
    function_term,
    read_condition,
    read_effect,
    read_number,
    typed_list,
)
from aspexplain.pddl.model import (
    Arithmetic,
    AtomTemplate,
    DurationBound,
    DurationTerm,
    EffectTemplate,
    Snap,
)
from aspexplain.pddl.requirements import FeatureUses
from aspexplain.pddl.sexpr import SExpr, SList, Token

_TIMES = {"start": "at start", "end": "at end"}
_NUMERIC_EFFECTS = ("increase", "decrease", "assign", "scale-up", "scale-down")


def read_duration(node: SExpr, action: str) -> tuple[DurationBound, ...]:
    """`(= ?duration X)`, `(<= ?duration X)`, `(>= ?duration X)` or an `and` of them."""
    bounds: list[DurationBound] = []
    for part in conjuncts(node, "a duration constraint such as (= ?duration 5)"):
        head = part.head()
        if head == "at":
            raise UnsupportedError(f"durative action '{action}': timed duration constraints "
                                   "('at start'/'at end' in :duration) are not supported",
                                   part.location)
        if head not in ("=", "<=", ">="):
            raise PDDLSyntaxError(f"durative action '{action}': expected (= ?duration X), "
                                  "(<= ?duration X) or (>= ?duration X)", part.location)
        if (len(part.items) != 3 or not isinstance(part.items[1], Token)
                or part.items[1].lower != "?duration"):
            raise PDDLSyntaxError(f"durative action '{action}': expected ({head} ?duration X)",
                                  part.location)
        bounds.append(DurationBound(head, _term(part.items[2]), part.location))
    if not bounds:
        raise PDDLSyntaxError(f"durative action '{action}': the duration constraint is empty",
                              node.location)
    return tuple(bounds)


def _term(node: SExpr) -> DurationTerm:
    """A number, a function term `(f a ?x)`, or `+ - * /` over such terms."""
    if isinstance(node, Token):
        if node.text.startswith("?"):
            raise UnsupportedError(f"'{node.text}' in a duration: only numbers and functions "
                                   "are supported", node.location)
        if node.text == "#t":
            raise UnsupportedError("continuous effects ('#t') are not supported", node.location)
        return read_number(node, "a duration")
    head = node.head()
    if head in ("+", "-", "*", "/"):
        parts = tuple(_term(item) for item in node.items[1:])
        if not parts or (head != "-" and len(parts) < 2) or (len(parts) > 2 and head in "-/"):
            raise PDDLSyntaxError(f"'{head}' in a duration takes two terms", node.location)
        return Arithmetic(head, parts, node.location)
    if not node.items or not isinstance(node.items[0], Token):
        raise PDDLSyntaxError("expected a number or a function term (f ?x ...) in a duration",
                              node.location)
    return function_term(node)


def _timed(node: SList, where: str, allowed: tuple[str, ...]) -> tuple[str, SExpr]:
    """(at start X) -> ("start", X); (over all X) -> ("all", X)."""
    if len(node.items) == 3 and all(isinstance(i, Token) for i in node.items[:2]):
        first, second = node.items[0], node.items[1]
        assert isinstance(first, Token) and isinstance(second, Token)
        key = f"{first.lower} {second.lower}"
        named = {"at start": "start", "at end": "end", "over all": "all"}.get(key)
        if named in allowed:
            return named, node.items[2]
        if named is not None:
            raise PDDLSyntaxError(f"'{key}' cannot be used in {where}", node.location)
    if node.head() == "at" and len(node.items) == 3 and isinstance(node.items[1], Token):
        raise UnsupportedError(f"'(at {node.items[1].text} ...)' in {where}: only 'at start' "
                               "and 'at end' are supported (timed literals are not)",
                               node.location)
    shown = " | ".join({"start": "(at start ...)", "end": "(at end ...)",
                        "all": "(over all ...)"}[a] for a in allowed)
    raise PDDLSyntaxError(f"expected {shown} in {where}", node.location)


def read_durative_condition(node: SExpr, uses: FeatureUses) -> dict[str, Snap]:
    """The at-start, over-all and at-end conditions: each a Snap of literals and formulas."""
    parts: dict[str, tuple[list, list]] = {key: ([], []) for key in ("start", "all", "end")}
    for current in conjuncts(node, "a timed condition such as (at start (p))"):
        _refuse_continuous(current)
        key, inner = _timed(current, "a durative action's :condition",
                            ("start", "all", "end"))
        literals, formulas = read_condition(inner, variables=True, where="preconditions",
                                            uses=uses)
        parts[key][0].extend(literals)
        parts[key][1].extend(formulas)
    return {key: Snap(precondition=tuple(lits), formulas=tuple(forms))
            for key, (lits, forms) in parts.items()}


def read_durative_effect(node: SExpr, uses: FeatureUses) -> dict[str, Snap]:
    """The at-start and at-end effects, `forall`s around or inside the timed parts."""
    snaps: dict[str, tuple[list[AtomTemplate], list[AtomTemplate], list[EffectTemplate]]] = {
        "start": ([], [], []), "end": ([], [], [])}
    _effect_parts(node, uses, snaps, None)
    return {key: Snap(add=tuple(add), delete=tuple(delete), effects=tuple(effects))
            for key, (add, delete, effects) in snaps.items()}


def _effect_parts(node: SExpr, uses: FeatureUses,
                  snaps: dict[str, tuple[list[AtomTemplate], list[AtomTemplate],
                                         list[EffectTemplate]]],
                  forall: SList | None) -> None:
    for current in conjuncts(node, "a timed effect such as (at end (p))"):
        _refuse_continuous(current)
        head = current.head()
        if head == "when":
            raise UnsupportedError("conditional effects ('when') inside durative actions are "
                                   "not supported", current.location)
        if head in _NUMERIC_EFFECTS:
            raise UnsupportedError(f"numeric fluents changed by effects ('{head}') are not "
                                   "supported (functions may only give durations)",
                                   current.location)
        if head == "forall":
            if len(current.items) != 3:
                raise PDDLSyntaxError("expected (forall (?x - type ...) EFFECT)",
                                      current.location)
            if forall is not None:
                raise UnsupportedError("nested 'forall' effects inside durative actions are "
                                       "not supported", current.location)
            _effect_parts(current.items[2], uses, snaps, current)
            continue
        key, inner = _timed(current, "a durative action's :effect", ("start", "end"))
        _refuse_inner(inner)
        add, delete, nested = read_effect(inner, uses)
        _refuse_conditions(nested)
        target = snaps[key]
        target[2].extend(nested)  # (at end (forall (?x) ...)): forall inside the time
        if forall is None:
            target[0].extend(add)
            target[1].extend(delete)
        else:
            bound = expect_list(forall.items[1], "a variable list (?x - type ...)")
            variables = tuple(typed_list(bound.items, "variable", variables=True, uses=uses))
            target[2].append(EffectTemplate(forall.location, variables, (), tuple(add),
                                            tuple(delete)))


def _refuse_inner(node: SExpr) -> None:
    """Numeric and conditional effects inside `(at start ...)`, named as such."""
    if not isinstance(node, SList):
        return
    for current in conjuncts(node, "an effect in parentheses"):
        head = current.head()
        if head in _NUMERIC_EFFECTS:
            raise UnsupportedError(f"numeric fluents changed by effects ('{head}') are not "
                                   "supported (functions may only give durations)",
                                   current.location)
        if head == "when":
            raise UnsupportedError("conditional effects ('when') inside durative actions are "
                                   "not supported", current.location)


def _refuse_conditions(effects: list[EffectTemplate] | tuple[EffectTemplate, ...]) -> None:
    for effect in effects:
        if effect.condition:
            raise UnsupportedError("conditional effects ('when') inside durative actions are "
                                   "not supported", effect.location)
        _refuse_conditions(effect.nested)


def _refuse_continuous(node: SList) -> None:
    todo: list[SExpr] = [node]
    while todo:
        current = todo.pop()
        if isinstance(current, Token):
            if current.text == "#t":
                raise UnsupportedError("continuous effects ('#t') are not supported",
                                       current.location)
        else:
            todo.extend(current.items)



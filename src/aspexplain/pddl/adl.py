"""Checks of the ADL parts of a domain and a problem (design-adl.md): formulas in
preconditions and goals, and when/forall effects, against the declared predicates, variables,
constants and types. Kept apart from pddl.py, which checks the STRIPS parts.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable

from aspexplain.errors import Location, PDDLSemanticError
from aspexplain.pddl.model import (
    ROOT_TYPE,
    AtomTemplate,
    Condition,
    Domain,
    EffectTemplate,
    FormulaTemplate,
    GroundLiteral,
    LiteralTemplate,
    TypedName,
)

# check(atom, variables in scope): the STRIPS check of one atom, given by the caller
AtomCheck = Callable[[AtomTemplate, set[str]], None]


def _bind(variables: Iterable[TypedName], scope: set[str],
          type_uses: list[tuple[str, Location]]) -> set[str]:
    bound = list(variables)
    type_uses.extend((t, v.name.location) for v in bound for t in v.types)
    return scope | {v.name.text.lower() for v in bound}


def check_condition(condition: Condition, scope: set[str], check: AtomCheck,
                    type_uses: list[tuple[str, Location]]) -> None:
    """Check every atom of a condition, with the variables its quantifiers bind."""
    todo: list[tuple[Condition, set[str]]] = [(condition, scope)]
    while todo:
        current, names = todo.pop()
        if isinstance(current, LiteralTemplate):
            check(current.atom, names)
            continue
        inner = _bind(current.variables, names, type_uses)
        todo.extend((part, inner) for part in current.parts)


def check_effect(effect: EffectTemplate, scope: set[str], check: AtomCheck,
                 type_uses: list[tuple[str, Location]]) -> None:
    """Check a when/forall effect: its condition, its plain effects and the nested ones."""
    todo = [(effect, scope)]
    while todo:
        current, names = todo.pop()
        inner = _bind(current.variables, names, type_uses)
        for part in current.condition:
            check_condition(part, inner, check, type_uses)
        for atom in (*current.add, *current.delete):
            if atom.predicate == "=":
                raise PDDLSemanticError("equality cannot be an effect", atom.location)
            check(atom, inner)
        todo.extend((nested, inner) for nested in current.nested)


def formula_atoms(formulas: Iterable[FormulaTemplate]) -> list[AtomTemplate]:
    """The atoms of goal formulas, in order, with the quantified variables left out of
    their terms' names (for the names declared nowhere)."""
    atoms: list[AtomTemplate] = []
    todo: list[Condition] = list(reversed(list(formulas)))
    while todo:
        current = todo.pop()
        if isinstance(current, LiteralTemplate):
            atoms.append(current.atom)
        else:
            todo.extend(reversed(current.parts))
    return atoms


def check_goal_formulas(formulas: Iterable[FormulaTemplate], domain: Domain,
                        check_ground: Callable[[GroundLiteral, Domain], None]) -> None:
    """The atoms of goal formulas: declared predicates (`check_ground`, the STRIPS check),
    and only bound variables; the quantifiers' types declared."""
    type_uses: list[tuple[str, Location]] = []

    def check(atom: AtomTemplate, scope: set[str]) -> None:
        check_ground(GroundLiteral(atom.predicate, atom.terms, True, atom.location), domain)
        for term in atom.terms:
            if term.startswith("?") and term not in scope:
                raise PDDLSemanticError(f"goal: undefined variable '{term}'", atom.location)

    for formula in formulas:
        check_condition(formula, set(), check, type_uses)
    for type_name, location in type_uses:
        if type_name != ROOT_TYPE and type_name not in domain.types:
            raise PDDLSemanticError(f"undefined type '{type_name}'", location)

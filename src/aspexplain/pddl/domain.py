"""Read PDDL domains and problems (STRIPS, negation, typing, constants, equality) into templates.

Names are compared case-insensitively; each keeps the spelling of its declaration. Whatever the
reader does not support is refused by name (a requirement, a section or a construct), never
silently dropped. Grounding the plan's steps against these templates is `grounding.py`'s job.

This module checks what the files declare against each other; the forms both files share are
read by `pddl_forms.py`, requirements and unsupported constructs are `requirements.py`'s, and the
model they produce is `pddl_model.py` (re-exported here, where the rest of aspexplain imports it).
The problem is read by `pddl_problem.py` (re-exported here too); its `:init` facts, millions in
a large problem, by `pddl_facts.py`.
"""

from __future__ import annotations

from types import ModuleType
from typing import TYPE_CHECKING

from aspexplain.errors import Location, PDDLSemanticError, PDDLSyntaxError, UnsupportedError
from aspexplain.pddl.adl import check_condition, check_effect
from aspexplain.pddl.forms import (
    declare,
    expect_list,
    expect_name,
    read_condition,
    read_define,
    read_effect,
    read_section,
    typed_list,
)
from aspexplain.pddl.model import (
    ROOT_TYPE,
    Action,
    Arithmetic,
    AtomTemplate,
    Domain,
    DurationBound,
    DurationTerm,
    Durative,
    EffectTemplate,
    FormulaTemplate,
    FunctionTerm,
    GroundLiteral,
    LiteralTemplate,
    Name,
    Predicate,
    Problem,
    Snap,
    TypedName,
)
from aspexplain.pddl.problem import parse_problem
from aspexplain.pddl.requirements import FeatureUses, read_requirements, refuse_section
from aspexplain.pddl.sexpr import SList, Token

if TYPE_CHECKING:  # decimal is imported where a number is read or summed
    from decimal import Decimal

__all__ = [
    "ROOT_TYPE",
    "Action",
    "AtomTemplate",
    "Domain",
    "GroundLiteral",
    "LiteralTemplate",
    "Name",
    "Predicate",
    "Problem",
    "TypedName",
    "parse_domain",
    "parse_problem",
]


def parse_domain(text: str, file: str) -> tuple[Domain, list[str]]:
    """Read a domain file; return it and any warnings (liberties taken)."""
    warnings: list[str] = []
    name, sections, _ = read_define(text, file, "domain")
    requirements: frozenset[str] | None = None
    types: dict[str, tuple[str, ...]] = {}
    type_names: dict[str, str] = {ROOT_TYPE: ROOT_TYPE}
    type_locations: dict[str, Location] = {}
    constants: dict[str, TypedName] = {}
    predicates: dict[str, Predicate] = {}
    raw_actions: list[tuple[SList, Token]] = []
    type_uses: list[tuple[str, Location]] = []
    declares_functions = False
    functions: dict[str, tuple[Name, int]] = {}
    uses = FeatureUses()
    for node in sections:
        head, section = read_section(node)
        if head == ":requirements":
            requirements = read_requirements(section)
        elif head == ":types":
            uses.note("typing", "typing (':types')", section.location)
            for entry in typed_list(section.items[1:], "type name", variables=False):
                key = entry.name.text.lower()
                if key == ROOT_TYPE:
                    continue  # some domains (tidybot) declare the root type itself
                types[key] = entry.types
                type_names[key] = entry.name.text
                type_locations[key] = entry.name.location
                type_uses.extend((t, entry.name.location) for t in entry.types)
        elif head == ":constants":
            entries = typed_list(section.items[1:], "constant", variables=False, uses=uses)
            declare(constants, entries, "constant")
            type_uses.extend((t, e.name.location) for e in entries for t in e.types)
        elif head == ":predicates":
            for item in section.items[1:]:
                declaration = expect_list(item, "a predicate declaration (name ?x ...)")
                if not declaration.items or not isinstance(declaration.items[0], Token):
                    raise PDDLSyntaxError("expected (name ?x ...)", declaration.location)
                pname = expect_name(declaration.items[0], "a predicate name")
                params = typed_list(declaration.items[1:], "variable", variables=True,
                                    uses=uses)
                warnings.extend(_repeated_parameters(pname, params))
                if pname.lower in predicates:
                    first = predicates[pname.lower].name.location
                    raise PDDLSemanticError(
                        f"predicate '{pname.text}' is declared twice (first at {first})",
                        pname.location,
                    )
                predicates[pname.lower] = Predicate(Name(pname.text, pname.location), tuple(params))
                type_uses.extend((t, p.name.location) for p in params for t in p.types)
        elif head == ":functions":
            # total-cost is the actions' cost (:action-costs); the others are static: they may
            # give durations (design-temporal.md 1) and costs
            declares_functions = True
            functions.update(_functions(section))
        elif head == ":action":
            if len(section.items) < 2:
                raise PDDLSyntaxError("expected an action name after :action", section.location)
            raw_actions.append((section, expect_name(section.items[1], "an action name")))
        elif head == ":durative-action":
            if len(section.items) < 2:
                raise PDDLSyntaxError("expected an action name after :durative-action",
                                      section.location)
            raw_actions.append((section, expect_name(section.items[1], "an action name")))
        else:
            refuse_section(section)
    actions: dict[str, Action] = {}
    undeclared: dict[str, Name] = {}
    for section, action_name in raw_actions:
        action = _action(section, action_name, predicates, constants, type_uses, undeclared,
                         uses, functions)
        if action_name.lower in actions:
            first = actions[action_name.lower].name.location
            raise PDDLSemanticError(
                f"action '{action_name.text}' is declared twice (first at {first})",
                action_name.location,
            )
        actions[action_name.lower] = action
    if any(a.durative is not None for a in actions.values()):
        # the temporal runs apply a snap's effects whatever the state (design-temporal.md 1)
        for action in actions.values():
            conditioned = _first_condition(action.effects)
            if conditioned is not None:
                raise UnsupportedError(
                    f"action '{action.name.text}': conditional effects ('when') in a domain "
                    "with durative actions are not supported", conditioned)
    for type_name, location in type_uses:
        if type_name != ROOT_TYPE and type_name not in types:
            raise PDDLSemanticError(f"undefined type '{type_name}'", location)
    _refuse_type_cycles(types, type_names, type_locations)
    warned: frozenset[str] = frozenset()
    if requirements is None:
        warnings.append(f"{name.location}: domain '{name.text}' has no :requirements; reading "
                        "it with every supported feature (negation, typing, equality)")
    else:
        feature_warnings, warned = uses.warnings(requirements)
        warnings.extend(feature_warnings)
    domain = Domain(name.text, file, requirements or frozenset(), types, type_names, constants,
                    predicates, actions, undeclared, declares_functions,
                    requirements_given=requirements is not None, warned_features=warned,
                    functions=functions)
    return domain, warnings


def _functions(section: SList) -> dict[str, tuple[Name, int]]:
    """`(:functions (f ?x - t) - number (g))`: each function's name and arity."""
    found: dict[str, tuple[Name, int]] = {}
    items = section.items[1:]
    i = 0
    while i < len(items):
        item = items[i]
        if isinstance(item, Token):
            if item.text == "-" and i + 1 < len(items):
                i += 2  # a function type: number, or an object type (refused where used)
                continue
            raise PDDLSyntaxError("expected a function declaration (f ?x ...)", item.location)
        if not item.items or not isinstance(item.items[0], Token):
            raise PDDLSyntaxError("expected a function declaration (f ?x ...)", item.location)
        fname = expect_name(item.items[0], "a function name")
        params = typed_list(item.items[1:], "variable", variables=True)
        found[fname.lower] = (Name(fname.text, fname.location), len(params))
        i += 1
    return found


def _repeated_parameters(predicate: Token, params: list[TypedName]) -> list[str]:
    """`(in ?obj ?obj)` (IPC 1998 logistics has it): in a declaration only each position's type
    counts, so the file is read as it is, with a warning; in an action it is an error."""
    first: dict[str, Location] = {}
    for param in params:
        key = param.name.text.lower()
        if key in first:
            return [f"{param.name.location}: predicate '{predicate.text}' names parameter "
                    f"'{param.name.text}' twice (first at {first[key]}); only positions count "
                    "in a declaration, so it is read as it is"]
        first[key] = param.name.location
    return []


def _refuse_type_cycles(
    types: dict[str, tuple[str, ...]], names: dict[str, str], locations: dict[str, Location]
) -> None:
    """Refuse `a - b b - a` and `a - a`: a type below itself has no meaning, and checking
    subtypes would otherwise answer whatever order the search happens to take."""
    done: set[str] = set()
    for start in types:
        if start in done:
            continue
        path: list[str] = []
        on_path: set[str] = set()
        todo: list[tuple[str, int]] = [(start, 0)]  # depth-first, without recursion
        while todo:
            current, depth = todo.pop()
            del path[depth:]
            on_path.intersection_update(path)
            if current in on_path:
                cycle = [*path[path.index(current):], current]
                shown = " - ".join(names[t] for t in cycle)
                raise PDDLSemanticError(
                    f"type cycle {shown}: a type cannot be a subtype of itself",
                    locations[cycle[0]],
                )
            if current in done:
                continue  # entered before and off the path now, so explored to the end
            done.add(current)
            path.append(current)
            on_path.add(current)
            parents = [t for t in types[current] if t in types]
            todo.extend((parent, depth + 1) for parent in reversed(parents))


def _action(
    section: SList,
    name: Token,
    predicates: dict[str, Predicate],
    constants: dict[str, TypedName],
    type_uses: list[tuple[str, Location]],
    undeclared: dict[str, Name],
    uses: FeatureUses,
    functions: dict[str, tuple[Name, int]] | None = None,
) -> Action:
    durative = section.head() == ":durative-action"
    duration: tuple[DurationBound, ...] = ()
    timed_conditions: dict[str, Snap] = {}
    timed_effects: dict[str, Snap] = {}
    parameters: list[TypedName] = []
    precondition: list[LiteralTemplate] = []
    formulas: list[FormulaTemplate] = []
    add: list[AtomTemplate] = []
    delete: list[AtomTemplate] = []
    effects: list[EffectTemplate] = []
    costs: list[Decimal | FunctionTerm] = []
    items = section.items[2:]
    seen: dict[str, Location] = {}
    if len(items) % 2:
        raise PDDLSyntaxError(f"action '{name.text}': expected ':key value' pairs",
                              items[-1].location)
    for key_node, value in zip(items[::2], items[1::2], strict=True):
        if not isinstance(key_node, Token) or not key_node.text.startswith(":"):
            raise PDDLSyntaxError(f"action '{name.text}': expected a key such as :parameters",
                                  key_node.location)
        key = key_node.lower
        if key in seen:
            # a second :effect would silently replace the first
            raise PDDLSyntaxError(
                f"action '{name.text}': '{key}' is given twice (first at {seen[key]})",
                key_node.location,
            )
        seen[key] = key_node.location
        if key == ":parameters":
            params = expect_list(value, "a parameter list (?x - type ...)")
            parameters = typed_list(params.items, "variable", variables=True, uses=uses)
            declare({}, parameters, f"action '{name.text}': parameter")
            type_uses.extend((t, p.name.location) for p in parameters for t in p.types)
        elif key == ":precondition" and not durative:
            precondition, formulas = read_condition(value, variables=True,
                                                    where="preconditions", uses=uses)
        elif key == ":effect" and not durative:
            add, delete, effects = read_effect(value, uses, costs=costs)
        elif key == ":effect":
            timed_effects = _temporal().read_durative_effect(value, uses)
        elif key == ":condition" and durative:
            timed_conditions = _temporal().read_durative_condition(value, uses)
        elif key == ":duration" and durative:
            duration = _temporal().read_duration(value, name.text)
        elif key in (":duration", ":condition"):
            raise PDDLSyntaxError(f"action '{name.text}': '{key}' belongs to a "
                                  ":durative-action, not an :action", key_node.location)
        elif key == ":precondition":
            raise PDDLSyntaxError(f"durative action '{name.text}': use :condition with "
                                  "(at start ...), (over all ...) and (at end ...), not "
                                  ":precondition", key_node.location)
        else:
            raise PDDLSyntaxError(f"action '{name.text}': unknown key '{key_node.text}'",
                                  key_node.location)
    if durative:
        if not duration:
            raise PDDLSyntaxError(f"durative action '{name.text}' has no :duration",
                                  name.location)
        none = Snap()
        timing = Durative(duration, _joined(timed_conditions.get("start", none),
                                            timed_effects.get("start", none)),
                          timed_conditions.get("all", none),
                          _joined(timed_conditions.get("end", none),
                                  timed_effects.get("end", none)))
        variables = {p.name.text.lower() for p in parameters}
        for bound in duration:
            _check_term(bound.term, variables, functions or {}, f"durative action '{name.text}'",
                        "its duration")
        for snap in (timing.start, timing.invariant, timing.end):
            _check_snap(snap, name, predicates, variables, constants, undeclared, type_uses)
        return Action(Name(name.text, name.location), tuple(parameters), (), (), (),
                      durative=timing)
    variables = {p.name.text.lower() for p in parameters}
    for literal in precondition:
        _check_atom(literal.atom, predicates, variables, constants, undeclared,
                    f"action '{name.text}'")
    for atom in (*add, *delete):
        if atom.predicate == "=":
            raise PDDLSemanticError("equality cannot be an effect", atom.location)
        _check_atom(atom, predicates, variables, constants, undeclared, f"action '{name.text}'")

    def check(atom: AtomTemplate, scope: set[str]) -> None:
        _check_atom(atom, predicates, scope, constants, undeclared, f"action '{name.text}'")

    for formula in formulas:
        check_condition(formula, variables, check, type_uses)
    for effect in effects:
        check_effect(effect, variables, check, type_uses)
    for cost in costs:
        _check_term(cost, variables, functions or {}, f"action '{name.text}'", "its cost")
    return Action(Name(name.text, name.location), tuple(parameters), tuple(precondition),
                  tuple(add), tuple(delete), tuple(formulas), tuple(effects),
                  cost=tuple(costs))


def _first_condition(effects: tuple[EffectTemplate, ...]) -> Location | None:
    for effect in effects:
        if effect.condition:
            return effect.location
        inner = _first_condition(effect.nested)
        if inner is not None:
            return inner
    return None


def _joined(condition: Snap, effect: Snap) -> Snap:
    return condition._replace(add=effect.add, delete=effect.delete, effects=effect.effects)


def _check_term(term: DurationTerm, variables: set[str], functions: dict[str, tuple[Name, int]],
                where: str, what: str) -> None:
    """A duration's (or a cost's) function terms name declared functions, with their arity
    and variables of the action; `where` names the action, `what` the term."""
    if isinstance(term, Arithmetic):
        for part in term.parts:
            _check_term(part, variables, functions, where, what)
    elif isinstance(term, FunctionTerm):
        declared = functions.get(term.name)
        if declared is None:
            raise PDDLSemanticError(f"{where}: undefined function '{term.name}' in {what}",
                                    term.location)
        if declared[1] != len(term.terms):
            raise PDDLSemanticError(f"{where}: function '{declared[0].text}' takes "
                                    f"{declared[1]} argument(s), given {len(term.terms)}",
                                    term.location)
        for arg in term.terms:
            if arg.startswith("?") and arg not in variables:
                raise PDDLSemanticError(f"{where}: undefined variable '{arg}' in {what}",
                                        term.location)


def _check_snap(snap: Snap, name: Token, predicates: dict[str, Predicate], variables: set[str],
                constants: dict[str, TypedName], undeclared: dict[str, Name],
                type_uses: list[tuple[str, Location]]) -> None:
    """What _action checks of an instantaneous action, for one timed part."""
    where = f"durative action '{name.text}'"
    for literal in snap.precondition:
        _check_atom(literal.atom, predicates, variables, constants, undeclared, where)
    for atom in (*snap.add, *snap.delete):
        if atom.predicate == "=":
            raise PDDLSemanticError("equality cannot be an effect", atom.location)
        _check_atom(atom, predicates, variables, constants, undeclared, where)

    def check(atom: AtomTemplate, scope: set[str]) -> None:
        _check_atom(atom, predicates, scope, constants, undeclared, where)

    for formula in snap.formulas:
        check_condition(formula, variables, check, type_uses)
    for effect in snap.effects:
        check_effect(effect, variables, check, type_uses)


def _check_atom(
    atom: AtomTemplate,
    predicates: dict[str, Predicate],
    variables: set[str],
    constants: dict[str, TypedName],
    undeclared: dict[str, Name],
    where: str,
) -> None:
    if atom.predicate == "=":
        if len(atom.terms) != 2:
            raise PDDLSemanticError("equality (= a b) takes two arguments", atom.location)
    elif atom.predicate not in predicates:
        raise PDDLSemanticError(f"{where}: undefined predicate '{atom.predicate}'",
                                atom.location)
    else:
        expected = len(predicates[atom.predicate].parameters)
        if len(atom.terms) != expected:
            declared = predicates[atom.predicate].name.text
            raise PDDLSemanticError(
                f"{where}: predicate '{declared}' takes {expected} argument(s), "
                f"given {len(atom.terms)}",
                atom.location,
            )
    for term, written in zip(atom.terms, atom.written, strict=True):
        if term.startswith("?"):
            if term not in variables:
                raise PDDLSemanticError(f"{where}: undefined variable '{term}'", atom.location)
        elif term not in constants:
            undeclared.setdefault(term, written)


def _temporal() -> ModuleType:
    """pddl/temporal.py, the reader of durative actions, imported when a domain has one: a
    sequential plan's start-up does not load it."""
    from aspexplain.pddl import temporal as module

    return module

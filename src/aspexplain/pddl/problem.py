"""Read a PDDL problem against its domain (pddl.py reads the domain, and re-exports this):
objects, init, goal, and the names the files use without declaring them."""

from __future__ import annotations

from typing import TYPE_CHECKING

from aspexplain.deadline import Deadline
from aspexplain.errors import Location, PDDLSemanticError, PDDLSyntaxError
from aspexplain.pddl.adl import check_goal_formulas, formula_atoms
from aspexplain.pddl.facts import GroundUses, read_init
from aspexplain.pddl.forms import (
    declare,
    expect_name,
    read_condition,
    read_define,
    read_section,
    typed_list,
)
from aspexplain.pddl.model import (
    ROOT_TYPE,
    TOTAL_COST,
    Domain,
    FormulaTemplate,
    FunctionTerm,
    GroundLiteral,
    Problem,
    TypedName,
)
from aspexplain.pddl.requirements import FeatureUses, read_requirements, refuse_section
from aspexplain.pddl.sexpr import SExpr, SList, Token

if TYPE_CHECKING:  # decimal is imported where a number is read or summed
    from decimal import Decimal


def parse_problem(text: str, file: str, domain: Domain,
                  deadline: Deadline | None = None) -> tuple[Problem, list[str]]:
    """Read a problem file against its domain; return it and any warnings. A problem of a
    hundred thousand objects takes seconds: `deadline` is polled after each section."""
    deadline = deadline or Deadline(None)
    warnings: list[str] = []
    name, sections, define_location = read_define(text, file, "problem")
    domain_name = ""
    objects: dict[str, TypedName] = {}
    init: list[GroundLiteral] = []
    goal: list[GroundLiteral] = []
    goal_formulas: list[FormulaTemplate] = []
    seen_goal = seen_init = False
    unchecked: list[GroundLiteral] = []  # the init facts that _check_ground must see
    numbers: dict[tuple[str, tuple[str, ...]], Decimal] = {}  # static functions
    places: dict[tuple[str, tuple[str, ...]], Location] = {}  # where each value is given
    metric = False
    other_metric = ""
    ground_uses = GroundUses(domain, objects)
    uses = FeatureUses()
    requirements: set[str] = set(domain.requirements)
    for node in sections:
        head, section = read_section(node)
        if head == ":domain":
            if len(section.items) != 2:
                raise PDDLSyntaxError("expected (:domain NAME)", section.location)
            token = expect_name(section.items[1], "a domain name")
            domain_name = token.text
            if token.lower != domain.name.lower():
                warnings.append(
                    f"{token.location}: problem names domain '{token.text}', "
                    f"the domain file defines '{domain.name}'"
                )
        elif head == ":requirements":
            requirements.update(read_requirements(section))
        elif head == ":objects":
            entries = typed_list(section.items[1:], "object", variables=False, uses=uses)
            declare(objects, entries, "object")
            known: set[tuple[str, ...]] = set()  # the types checked: often one for thousands
            for entry in entries:
                if entry.types not in known:
                    for type_name in entry.types:
                        if type_name != ROOT_TYPE and type_name not in domain.types:
                            raise PDDLSemanticError(f"undefined type '{type_name}'",
                                                    entry.name.location)
                    known.add(entry.types)
                if domain.constants:
                    warnings.extend(_object_as_constant(entry, domain))
        elif head == ":init":
            seen_init = True
            read_init(section, domain, ground_uses, init, unchecked, numbers, places)
        elif head == ":goal":
            if len(section.items) != 2:
                raise PDDLSyntaxError("expected (:goal CONDITION)", section.location)
            seen_goal = True
            literals, formulas = read_condition(section.items[1], variables=False,
                                                where="goals", uses=uses)
            goal_formulas += formulas
            for literal in literals:
                ground_uses.note(literal.atom)
                goal.append(GroundLiteral(literal.atom.predicate, literal.atom.terms,
                                          literal.positive, literal.atom.location))
        elif head == ":metric":
            # plan quality plays no part in the explanation; minimizing total-cost makes the
            # planner's plans the cheapest (other metrics, such as total-time, are not read)
            if _minimizes_cost(section):
                metric = True
            else:
                other_metric = f"{section.location}: ({' '.join(map(_shown, section.items))})"
        else:
            refuse_section(section)
        deadline.poll(len(section.items), lambda: f"reading {file}")
    if not seen_goal:
        raise PDDLSyntaxError("the problem has no (:goal ...) section", define_location)
    if not seen_init:
        warnings.append(f"{define_location}: problem '{name.text}' has no :init section; "
                        "reading the initial state as empty")
    if domain.requirements_given:
        warnings.extend(uses.warnings(frozenset(requirements), domain.warned_features)[0])
    for ground in (*unchecked, *goal):
        _check_ground(ground, domain)
    check_goal_formulas(goal_formulas, domain, _check_ground)
    for atom in formula_atoms(goal_formulas):
        ground_uses.note(atom)
    warnings.extend(_declare_undeclared(domain, objects, ground_uses))
    _refuse_negative_costs(domain, numbers, places)
    problem = Problem(name.text, file, domain_name, objects, tuple(init), tuple(goal),
                      tuple(goal_formulas), numbers, metric, other_metric)
    return problem, warnings


def _shown(item: SExpr) -> str:
    """An S-expression as written, with single spaces."""
    if isinstance(item, Token):
        return item.text
    return "(" + " ".join(map(_shown, item.items)) + ")"


def _minimizes_cost(section: SList) -> bool:
    """Whether a :metric section is `(:metric minimize (total-cost))`."""
    items = section.items
    return (len(items) == 3 and isinstance(items[1], Token) and items[1].lower == "minimize"
            and isinstance(items[2], SList) and len(items[2].items) == 1
            and items[2].head() == TOTAL_COST)


def _refuse_negative_costs(domain: Domain, numbers: dict[tuple[str, tuple[str, ...]], Decimal],
                           places: dict[tuple[str, tuple[str, ...]], Location]) -> None:
    """A function that gives an action's cost has no negative value (the first refused, in
    file order): the cheapest plan would be unbounded, and the planner's proof needs costs
    of at least 0."""
    used = {term.name for action in domain.actions.values() for term in action.cost
            if isinstance(term, FunctionTerm)}
    negative = [key for key, value in numbers.items() if key[0] in used and value < 0]
    if negative:
        first = min(negative, key=lambda k: (places[k].line, places[k].column))
        shown = " ".join((domain.functions[first[0]][0].text, *first[1]))
        raise PDDLSemanticError(f"negative action cost: ({shown}) is {numbers[first]}, and "
                                "action costs must not be negative", places[first])


def _declare_undeclared(
    domain: Domain, objects: dict[str, TypedName], ground_uses: GroundUses
) -> list[str]:
    """Names that the domain's actions or the problem's init and goal use, but that neither
    file declares, become untyped objects, with one warning each at their first use.

    Files written for plan-explainer (Lindner & Olz's own tool) take this liberty: its
    proxemics example has `(at goal)` in an effect and in the goal, and declares no `goal`.
    That tool explains such files, so aspexplain reads them too, and says so. A plan step that
    names an object used nowhere stays an error (grounding.py)."""
    warnings: list[str] = []
    undeclared = dict(domain.undeclared_constants)
    for term, written in ground_uses.first.items():
        if not ground_uses.declared(term):  # its first use may come before :objects
            undeclared.setdefault(term, written)
    for key, first in undeclared.items():
        if key in objects:
            warnings.append(f"{first.location}: the domain uses '{objects[key].name.text}' as a "
                            "constant, but only the problem declares it (as an object)")
        else:
            objects[key] = TypedName(first, (ROOT_TYPE,))
            warnings.append(f"{first.location}: '{first.text}' is declared nowhere (neither a "
                            "domain constant nor a problem object); reading it as an untyped "
                            "object")
    return warnings


def _object_as_constant(entry: TypedName, domain: Domain) -> list[str]:
    """An object that is also a domain constant: with another type it is two declarations
    that contradict each other (which one would a step's type check believe?); with the same
    type it is merely said twice, so it is a warning."""
    constant = domain.constants.get(entry.name.text.lower())
    if constant is None:
        return []
    if set(constant.types) != set(entry.types):
        raise PDDLSemanticError(
            f"object '{entry.name.text}' is declared of type {_shown_types(entry, domain)}, "
            f"but the domain declares it as a constant of type {_shown_types(constant, domain)} "
            f"(at {constant.name.location})",
            entry.name.location,
        )
    return [f"{entry.name.location}: '{entry.name.text}' is a domain constant (at "
            f"{constant.name.location}) and is declared again as an object; reading them as one"]


def _shown_types(entry: TypedName, domain: Domain) -> str:
    return " or ".join(domain.type_names.get(t, t) for t in entry.types)


def _check_ground(literal: GroundLiteral, domain: Domain) -> None:
    if literal.predicate == "=":
        if len(literal.args) != 2:
            raise PDDLSemanticError("equality (= a b) takes two arguments", literal.location)
    elif literal.predicate not in domain.predicates:
        raise PDDLSemanticError(f"undefined predicate '{literal.predicate}'", literal.location)
    else:
        predicate = domain.predicates[literal.predicate]
        if len(literal.args) != len(predicate.parameters):
            raise PDDLSemanticError(
                f"predicate '{predicate.name.text}' takes {len(predicate.parameters)} "
                f"argument(s), given {len(literal.args)}",
                literal.location,
            )

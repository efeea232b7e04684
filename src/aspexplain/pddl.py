"""Read PDDL domains and problems (STRIPS, negation, typing, constants, equality) into templates.

Names are compared case-insensitively; each keeps the spelling of its declaration. Whatever the
reader does not support is refused by name (a requirement, a section or a construct), never
silently dropped. Grounding the plan's steps against these templates is `grounding.py`'s job.
"""

from __future__ import annotations

from dataclasses import dataclass

from aspexplain.errors import Location, PDDLSemanticError, PDDLSyntaxError, UnsupportedError
from aspexplain.sexpr import SExpr, SList, Token, parse

ROOT_TYPE = "object"

SUPPORTED_REQUIREMENTS = frozenset(
    {":strips", ":typing", ":negative-preconditions", ":equality", ":action-costs"}
)
# Requirements that only name constructs: accepted as declarations, refused where used.
CONSTRUCT_REQUIREMENTS = frozenset(
    {
        ":adl",
        ":disjunctive-preconditions",
        ":existential-preconditions",
        ":universal-preconditions",
        ":quantified-preconditions",
        ":conditional-effects",
    }
)
UNSUPPORTED_REQUIREMENTS = {
    ":numeric-fluents": "numeric fluents",
    ":fluents": "numeric fluents",
    ":object-fluents": "object fluents",
    ":durative-actions": "durative actions",
    ":duration-inequalities": "duration inequalities",
    ":continuous-effects": "continuous effects",
    ":derived-predicates": "derived predicates",
    ":timed-initial-literals": "timed initial literals",
    ":preferences": "preferences",
    ":constraints": "state trajectory constraints",
}
UNSUPPORTED_CONSTRUCTS = {
    "or": "disjunctive preconditions ('or')",
    "imply": "implications ('imply')",
    "exists": "existential preconditions ('exists')",
    "forall": "universal quantification ('forall')",
    "when": "conditional effects ('when')",
    "assign": "numeric effects ('assign')",
    "scale-up": "numeric effects ('scale-up')",
    "scale-down": "numeric effects ('scale-down')",
    "<": "numeric comparisons ('<')",
    ">": "numeric comparisons ('>')",
    "<=": "numeric comparisons ('<=')",
    ">=": "numeric comparisons ('>=')",
    "preference": "preferences ('preference')",
}
UNSUPPORTED_SECTIONS = {
    ":durative-action": "durative actions",
    ":derived": "derived predicates",
    ":process": "processes",
    ":event": "events",
    ":constraints": "state trajectory constraints",
}
TOTAL_COST = "total-cost"


@dataclass(frozen=True)
class Name:
    """A declared name: canonical spelling and where it was declared."""

    text: str
    location: Location


@dataclass(frozen=True)
class TypedName:
    """A parameter, constant or object with the types it may have (`either` gives several)."""

    name: Name
    types: tuple[str, ...]


@dataclass(frozen=True)
class AtomTemplate:
    """`(pred t1 .. tk)` where each term is a `?variable` or a constant name, lower-cased."""

    predicate: str
    terms: tuple[str, ...]
    location: Location


@dataclass(frozen=True)
class LiteralTemplate:
    """An atom template or its negation; predicate '=' is equality."""

    atom: AtomTemplate
    positive: bool


@dataclass(frozen=True)
class Predicate:
    name: Name
    parameters: tuple[TypedName, ...]


@dataclass(frozen=True)
class Action:
    name: Name
    parameters: tuple[TypedName, ...]
    precondition: tuple[LiteralTemplate, ...]
    add: tuple[AtomTemplate, ...]
    delete: tuple[AtomTemplate, ...]


@dataclass(frozen=True)
class Domain:
    name: str
    file: str
    requirements: frozenset[str]
    types: dict[str, tuple[str, ...]]
    type_names: dict[str, str]
    constants: dict[str, TypedName]
    predicates: dict[str, Predicate]
    actions: dict[str, Action]
    # names the actions use as constants without declaring them: a liberty some files take,
    # settled when the problem declares them as objects (see parse_problem)
    undeclared_constants: dict[str, Location]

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


@dataclass(frozen=True)
class GroundLiteral:
    """A ground literal of the problem (init or goal), names lower-cased."""

    predicate: str
    args: tuple[str, ...]
    positive: bool
    location: Location


@dataclass(frozen=True)
class Problem:
    name: str
    file: str
    domain_name: str
    objects: dict[str, TypedName]
    init: tuple[GroundLiteral, ...]
    goal: tuple[GroundLiteral, ...]


def _expect_list(node: SExpr, what: str) -> SList:
    if not isinstance(node, SList):
        raise PDDLSyntaxError(f"expected {what}, found '{node.text}'", node.location)
    return node


def _expect_name(node: SExpr, what: str) -> Token:
    if not isinstance(node, Token):
        raise PDDLSyntaxError(f"expected {what}, found a list", node.location)
    if node.text.startswith(("?", ":")) or node.text == "-":
        raise PDDLSyntaxError(f"expected {what}, found '{node.text}'", node.location)
    return node


def _define(text: str, file: str, kind: str) -> tuple[Token, list[SExpr], Location]:
    """Check the `(define (KIND name) ...)` frame; return the name token and the sections."""
    top = parse(text, file)
    if not top:
        raise PDDLSyntaxError(f"empty file: expected (define ({kind} ...) ...)",
                              Location(file, 1, 1))
    if len(top) > 1:
        raise PDDLSyntaxError("unexpected text after the closing ')' of define", top[1].location)
    define = _expect_list(top[0], "(define ...)")
    if define.head() != "define":
        raise PDDLSyntaxError(f"expected (define ({kind} ...) ...)", define.location)
    if len(define.items) < 2:
        raise PDDLSyntaxError(f"expected ({kind} NAME) after define", define.location)
    header = _expect_list(define.items[1], f"({kind} NAME)")
    if header.head() != kind or len(header.items) != 2:
        other = "problem" if kind == "domain" else "domain"
        if header.head() == other:
            raise PDDLSyntaxError(f"this is a {other} file, expected a {kind}", header.location)
        raise PDDLSyntaxError(f"expected ({kind} NAME)", header.location)
    name = _expect_name(header.items[1], f"a {kind} name")
    return name, list(define.items[2:]), define.location


def _section(node: SExpr) -> tuple[str, SList]:
    section = _expect_list(node, "a section such as (:predicates ...)")
    head = section.head()
    if not head.startswith(":"):
        raise PDDLSyntaxError("expected a section keyword such as ':action'", section.location)
    return head, section


def _typed_list(items: tuple[SExpr, ...], what: str, variables: bool) -> list[TypedName]:
    """Read `a b - t c - (either u v) d` into names with their types (default `object`)."""
    result: list[TypedName] = []
    pending: list[Token] = []
    i = 0
    while i < len(items):
        item = items[i]
        if isinstance(item, Token) and item.text == "-":
            if not pending:
                raise PDDLSyntaxError(f"'-' without a {what} before it", item.location)
            if i + 1 >= len(items):
                raise PDDLSyntaxError("expected a type after '-'", item.location)
            types = _type_spec(items[i + 1])
            result.extend(TypedName(Name(t.text, t.location), types) for t in pending)
            pending = []
            i += 2
            continue
        if not isinstance(item, Token):
            raise PDDLSyntaxError(f"expected a {what}, found a list", item.location)
        if variables != item.text.startswith("?") or item.text.startswith(":"):
            raise PDDLSyntaxError(f"expected a {what}, found '{item.text}'", item.location)
        pending.append(item)
        i += 1
    result.extend(TypedName(Name(t.text, t.location), (ROOT_TYPE,)) for t in pending)
    return result


def _type_spec(node: SExpr) -> tuple[str, ...]:
    if isinstance(node, Token):
        return (_expect_name(node, "a type name").lower,)
    if node.head() != "either" or len(node.items) < 2:
        raise PDDLSyntaxError("expected a type name or (either TYPE ...)", node.location)
    return tuple(_expect_name(t, "a type name").lower for t in node.items[1:])


def _requirements(section: SList) -> frozenset[str]:
    names: set[str] = set()
    for item in section.items[1:]:
        if not isinstance(item, Token):
            raise PDDLSyntaxError("expected a requirement such as :strips", item.location)
        token = item
        key = token.lower
        if key in UNSUPPORTED_REQUIREMENTS:
            raise UnsupportedError(
                f"requirement {key} ({UNSUPPORTED_REQUIREMENTS[key]}) is not supported; "
                "aspexplain handles STRIPS with negation, typing, constants and equality",
                token.location,
            )
        if key not in SUPPORTED_REQUIREMENTS and key not in CONSTRUCT_REQUIREMENTS:
            raise PDDLSyntaxError(f"unknown requirement '{token.text}'", token.location)
        names.add(key)
    return frozenset(names)


def _declare(table: dict[str, TypedName], entries: list[TypedName], what: str) -> None:
    for entry in entries:
        key = entry.name.text.lower()
        if key in table:
            first = table[key].name.location
            raise PDDLSemanticError(
                f"{what} '{entry.name.text}' is declared twice (first at {first})",
                entry.name.location,
            )
        table[key] = entry


def _atom(node: SList, variables: bool) -> AtomTemplate:
    if not node.items:
        raise PDDLSyntaxError("expected an atom such as (on ?x ?y), found ()", node.location)
    head = node.items[0]
    if not isinstance(head, Token):
        raise PDDLSyntaxError("expected a predicate name, found a list", head.location)
    terms: list[str] = []
    for term in node.items[1:]:
        if not isinstance(term, Token):
            raise PDDLSyntaxError(
                f"expected a name as argument of '{head.text}', found a list", term.location
            )
        if term.text.startswith("?") and not variables:
            raise PDDLSyntaxError(f"variable '{term.text}' in a ground atom", term.location)
        terms.append(term.lower)
    return AtomTemplate(head.lower, tuple(terms), node.location)


def _refuse_construct(node: SList) -> None:
    head = node.head()
    if head in UNSUPPORTED_CONSTRUCTS:
        raise UnsupportedError(f"{UNSUPPORTED_CONSTRUCTS[head]} is not supported", node.location)


def _condition(node: SExpr, variables: bool) -> list[LiteralTemplate]:
    """Read a conjunction of literals (preconditions and goals)."""
    literals: list[LiteralTemplate] = []
    todo = [node]
    while todo:
        current = _expect_list(todo.pop(), "a condition in parentheses")
        head = current.head()
        if not current.items:
            continue
        if head == "and":
            todo.extend(reversed(current.items[1:]))
            continue
        _refuse_construct(current)
        if head == "not":
            if len(current.items) != 2:
                raise PDDLSyntaxError("(not ...) takes exactly one atom", current.location)
            inner = _expect_list(current.items[1], "an atom after not")
            _refuse_construct(inner)
            if inner.head() in ("not", "and"):
                raise UnsupportedError(
                    f"negated '{inner.head()}' is not supported: negate single atoms",
                    inner.location,
                )
            literals.append(LiteralTemplate(_atom(inner, variables), False))
        else:
            literals.append(LiteralTemplate(_atom(current, variables), True))
    return literals


def _effect(node: SExpr) -> tuple[list[AtomTemplate], list[AtomTemplate]]:
    add: list[AtomTemplate] = []
    delete: list[AtomTemplate] = []
    todo = [node]
    while todo:
        current = _expect_list(todo.pop(), "an effect in parentheses")
        head = current.head()
        if not current.items:
            continue
        if head == "and":
            todo.extend(reversed(current.items[1:]))
            continue
        if head in ("increase", "decrease"):
            target = current.items[1] if len(current.items) == 3 else None
            if isinstance(target, SList) and target.head() == TOTAL_COST:
                continue  # :action-costs: the cost fluent plays no part in the explanation
            raise UnsupportedError(
                f"numeric effects ('{head}') are not supported", current.location
            )
        _refuse_construct(current)
        if head == "not":
            if len(current.items) != 2:
                raise PDDLSyntaxError("(not ...) takes exactly one atom", current.location)
            inner = _expect_list(current.items[1], "an atom after not")
            _refuse_construct(inner)
            delete.append(_atom(inner, True))
        else:
            add.append(_atom(current, True))
    return add, delete


def parse_domain(text: str, file: str) -> tuple[Domain, list[str]]:
    """Read a domain file; return it and any warnings (liberties taken)."""
    warnings: list[str] = []
    name, sections, _ = _define(text, file, "domain")
    requirements: frozenset[str] | None = None
    types: dict[str, tuple[str, ...]] = {}
    type_names: dict[str, str] = {ROOT_TYPE: ROOT_TYPE}
    constants: dict[str, TypedName] = {}
    predicates: dict[str, Predicate] = {}
    raw_actions: list[tuple[SList, Token]] = []
    type_uses: list[tuple[str, Location]] = []
    for node in sections:
        head, section = _section(node)
        if head == ":requirements":
            requirements = _requirements(section)
        elif head == ":types":
            for entry in _typed_list(section.items[1:], "type name", variables=False):
                key = entry.name.text.lower()
                if key == ROOT_TYPE:
                    continue  # some domains (tidybot) declare the root type itself
                types[key] = tuple(t for t in entry.types if t != key)
                type_names[key] = entry.name.text
                type_uses.extend((t, entry.name.location) for t in entry.types)
        elif head == ":constants":
            entries = _typed_list(section.items[1:], "constant", variables=False)
            _declare(constants, entries, "constant")
            type_uses.extend((t, e.name.location) for e in entries for t in e.types)
        elif head == ":predicates":
            for item in section.items[1:]:
                declaration = _expect_list(item, "a predicate declaration (name ?x ...)")
                if not declaration.items or not isinstance(declaration.items[0], Token):
                    raise PDDLSyntaxError("expected (name ?x ...)", declaration.location)
                pname = _expect_name(declaration.items[0], "a predicate name")
                params = _typed_list(declaration.items[1:], "variable", variables=True)
                if pname.lower in predicates:
                    first = predicates[pname.lower].name.location
                    raise PDDLSemanticError(
                        f"predicate '{pname.text}' is declared twice (first at {first})",
                        pname.location,
                    )
                predicates[pname.lower] = Predicate(Name(pname.text, pname.location), tuple(params))
                type_uses.extend((t, p.name.location) for p in params for t in p.types)
        elif head == ":functions":
            continue  # only total-cost is meaningful to us, and it is ignored
        elif head == ":action":
            if len(section.items) < 2:
                raise PDDLSyntaxError("expected an action name after :action", section.location)
            raw_actions.append((section, _expect_name(section.items[1], "an action name")))
        elif head in UNSUPPORTED_SECTIONS:
            raise UnsupportedError(f"{UNSUPPORTED_SECTIONS[head]} ('{head}') are not supported",
                                   section.location)
        else:
            raise PDDLSyntaxError(f"unknown section keyword '{section.items[0].text}'",
                                  section.location)
    if requirements is None:
        warnings.append(f"{name.location}: domain '{name.text}' has no :requirements; reading "
                        "it with every supported feature (negation, typing, equality)")
        requirements = frozenset()
    actions: dict[str, Action] = {}
    undeclared: dict[str, Location] = {}
    for section, action_name in raw_actions:
        action = _action(section, action_name, predicates, constants, type_uses, undeclared)
        if action_name.lower in actions:
            first = actions[action_name.lower].name.location
            raise PDDLSemanticError(
                f"action '{action_name.text}' is declared twice (first at {first})",
                action_name.location,
            )
        actions[action_name.lower] = action
    for type_name, location in type_uses:
        if type_name != ROOT_TYPE and type_name not in types:
            raise PDDLSemanticError(f"undefined type '{type_name}'", location)
    domain = Domain(name.text, file, requirements, types, type_names, constants, predicates,
                    actions, undeclared)
    return domain, warnings


def _action(
    section: SList,
    name: Token,
    predicates: dict[str, Predicate],
    constants: dict[str, TypedName],
    type_uses: list[tuple[str, Location]],
    undeclared: dict[str, Location],
) -> Action:
    parameters: list[TypedName] = []
    precondition: list[LiteralTemplate] = []
    add: list[AtomTemplate] = []
    delete: list[AtomTemplate] = []
    items = section.items[2:]
    if len(items) % 2:
        raise PDDLSyntaxError(f"action '{name.text}': expected ':key value' pairs",
                              items[-1].location)
    for key_node, value in zip(items[::2], items[1::2], strict=True):
        if not isinstance(key_node, Token) or not key_node.text.startswith(":"):
            raise PDDLSyntaxError(f"action '{name.text}': expected a key such as :parameters",
                                  key_node.location)
        key = key_node.lower
        if key == ":parameters":
            params = _expect_list(value, "a parameter list (?x - type ...)")
            parameters = _typed_list(params.items, "variable", variables=True)
            type_uses.extend((t, p.name.location) for p in parameters for t in p.types)
        elif key == ":precondition":
            precondition = _condition(value, variables=True)
        elif key == ":effect":
            add, delete = _effect(value)
        elif key in (":duration", ":condition"):
            raise UnsupportedError(f"durative actions ('{key}') are not supported",
                                   key_node.location)
        else:
            raise PDDLSyntaxError(f"action '{name.text}': unknown key '{key_node.text}'",
                                  key_node.location)
    variables = {p.name.text.lower() for p in parameters}
    for literal in precondition:
        _check_atom(literal.atom, predicates, variables, constants, undeclared,
                    f"action '{name.text}'")
    for atom in (*add, *delete):
        if atom.predicate == "=":
            raise PDDLSemanticError("equality cannot be an effect", atom.location)
        _check_atom(atom, predicates, variables, constants, undeclared, f"action '{name.text}'")
    return Action(Name(name.text, name.location), tuple(parameters), tuple(precondition),
                  tuple(add), tuple(delete))


def _check_atom(
    atom: AtomTemplate,
    predicates: dict[str, Predicate],
    variables: set[str],
    constants: dict[str, TypedName],
    undeclared: dict[str, Location],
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
    for term in atom.terms:
        if term.startswith("?"):
            if term not in variables:
                raise PDDLSemanticError(f"{where}: undefined variable '{term}'", atom.location)
        elif term not in constants:
            undeclared.setdefault(term, atom.location)


def parse_problem(text: str, file: str, domain: Domain) -> tuple[Problem, list[str]]:
    """Read a problem file against its domain; return it and any warnings."""
    warnings: list[str] = []
    name, sections, define_location = _define(text, file, "problem")
    domain_name = ""
    objects: dict[str, TypedName] = {}
    init: list[GroundLiteral] = []
    goal: list[GroundLiteral] = []
    seen_goal = seen_init = False
    for node in sections:
        head, section = _section(node)
        if head == ":domain":
            if len(section.items) != 2:
                raise PDDLSyntaxError("expected (:domain NAME)", section.location)
            token = _expect_name(section.items[1], "a domain name")
            domain_name = token.text
            if token.lower != domain.name.lower():
                warnings.append(
                    f"{token.location}: problem names domain '{token.text}', "
                    f"the domain file defines '{domain.name}'"
                )
        elif head == ":requirements":
            _requirements(section)
        elif head == ":objects":
            entries = _typed_list(section.items[1:], "object", variables=False)
            _declare(objects, entries, "object")
            for entry in entries:
                for type_name in entry.types:
                    if type_name != ROOT_TYPE and type_name not in domain.types:
                        raise PDDLSemanticError(f"undefined type '{type_name}'",
                                                entry.name.location)
        elif head == ":init":
            seen_init = True
            for item in section.items[1:]:
                fact = _expect_list(item, "an initial fact in parentheses")
                if fact.head() == "=":
                    # (= (total-cost) 0) under :action-costs: the cost fluent is ignored
                    if len(fact.items) == 3 and isinstance(fact.items[1], SList):
                        continue
                    raise UnsupportedError("equalities in :init are not supported",
                                           fact.location)
                _refuse_construct(fact)
                if fact.head() == "not":
                    continue  # closed world: a negative initial fact says nothing new
                atom = _atom(fact, variables=False)
                init.append(GroundLiteral(atom.predicate, atom.terms, True, atom.location))
        elif head == ":goal":
            if len(section.items) != 2:
                raise PDDLSyntaxError("expected (:goal CONDITION)", section.location)
            seen_goal = True
            for literal in _condition(section.items[1], variables=False):
                goal.append(GroundLiteral(literal.atom.predicate, literal.atom.terms,
                                          literal.positive, literal.atom.location))
        elif head == ":metric":
            continue  # plan quality plays no part in the explanation
        elif head in UNSUPPORTED_SECTIONS:
            raise UnsupportedError(f"{UNSUPPORTED_SECTIONS[head]} ('{head}') are not supported",
                                   section.location)
        else:
            raise PDDLSyntaxError(f"unknown section keyword '{section.items[0].text}'",
                                  section.location)
    if not seen_goal:
        raise PDDLSyntaxError("the problem has no (:goal ...) section", define_location)
    if not seen_init:
        warnings.append(f"{define_location}: problem '{name.text}' has no :init section; "
                        "reading the initial state as empty")
    for constant, location in domain.undeclared_constants.items():
        if constant not in objects:
            raise PDDLSemanticError(f"undefined constant '{constant}'", location)
        warnings.append(f"{location}: the domain uses '{objects[constant].name.text}' as a "
                        "constant, but only the problem declares it (as an object)")
    names = {**domain.constants, **objects}
    for literal in (*init, *goal):
        _check_ground(literal, domain, names)
    problem = Problem(name.text, file, domain_name, objects, tuple(init), tuple(goal))
    return problem, warnings


def _check_ground(literal: GroundLiteral, domain: Domain, names: dict[str, TypedName]) -> None:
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
    for arg in literal.args:
        if arg not in names:
            raise PDDLSemanticError(f"undefined object '{arg}'", literal.location)

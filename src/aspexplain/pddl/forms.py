"""Readers of the PDDL forms domains and problems share: the define frame, sections, typed
lists, atoms, conditions and effects.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING

from aspexplain.errors import Location, PDDLSemanticError, PDDLSyntaxError, UnsupportedError
from aspexplain.pddl.model import (
    ROOT_TYPE,
    TOTAL_COST,
    AtomTemplate,
    Condition,
    EffectTemplate,
    FormulaTemplate,
    FunctionTerm,
    LiteralTemplate,
    Name,
    TypedName,
)
from aspexplain.pddl.requirements import UNSUPPORTED_CONSTRUCTS, FeatureUses, refuse_construct
from aspexplain.pddl.sexpr import SExpr, SList, Token, parse

if TYPE_CHECKING:  # decimal is imported where a number is read or summed
    from decimal import Decimal


def describe(node: SExpr) -> str:
    """How a message shows what was found: a name, or the start of a list."""
    if isinstance(node, Token):
        return f"'{node.text}'"
    if not node.items:
        return "'()'"
    if isinstance(node.items[0], Token):
        more = " ..." if len(node.items) > 1 else ""
        return f"'({node.items[0].text}{more})'"
    return "a list"


def expect_list(node: SExpr, what: str) -> SList:
    if not isinstance(node, SList):
        raise PDDLSyntaxError(f"expected {what}, found '{node.text}'", node.location)
    return node


def expect_name(node: SExpr, what: str) -> Token:
    if not isinstance(node, Token):
        raise PDDLSyntaxError(f"expected {what}, found a list", node.location)
    if node.text.startswith(("?", ":")) or node.text == "-":
        raise PDDLSyntaxError(f"expected {what}, found '{node.text}'", node.location)
    return node


def read_define(text: str, file: str, kind: str) -> tuple[Token, list[SExpr], Location]:
    """Check the `(define (KIND name) ...)` frame; return the name token and the sections."""
    top = parse(text, file)
    if not top:
        raise PDDLSyntaxError(f"empty file: expected (define ({kind} ...) ...)",
                              Location(file, 1, 1))
    define = top[0]
    # checked before the text after it, so that a file without define does not get a message
    # about "the closing ')' of define"
    if not isinstance(define, SList) or define.head() != "define":
        raise PDDLSyntaxError(f"expected (define ({kind} NAME) ...), found {describe(define)}",
                              define.location)
    if len(top) > 1:
        raise PDDLSyntaxError("unexpected text after the closing ')' of define", top[1].location)
    if len(define.items) < 2:
        raise PDDLSyntaxError(f"expected ({kind} NAME) after define", define.location)
    header = expect_list(define.items[1], f"({kind} NAME)")
    if header.head() != kind or len(header.items) != 2:
        other = "problem" if kind == "domain" else "domain"
        if header.head() == other:
            raise PDDLSyntaxError(f"this is a {other} file, expected a {kind}", header.location)
        raise PDDLSyntaxError(f"expected ({kind} NAME)", header.location)
    name = expect_name(header.items[1], f"a {kind} name")
    return name, list(define.items[2:]), define.location


def read_section(node: SExpr) -> tuple[str, SList]:
    section = expect_list(node, "a section such as (:predicates ...)")
    head = section.head()
    if not head.startswith(":"):
        raise PDDLSyntaxError("expected a section keyword such as ':action'", section.location)
    return head, section


def typed_list(
    items: tuple[SExpr, ...], what: str, variables: bool, uses: FeatureUses | None = None
) -> list[TypedName]:
    """Read `a b - t c - (either u v) d` into names with their types (default `object`);
    each `-` is a use of typing, noted in `uses`."""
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
            types = type_spec(items[i + 1])
            if uses is not None:
                uses.note("typing", "typing ('- TYPE')", item.location)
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


def type_spec(node: SExpr) -> tuple[str, ...]:
    if isinstance(node, Token):
        return (expect_name(node, "a type name").lower,)
    if node.head() != "either" or len(node.items) < 2:
        raise PDDLSyntaxError("expected a type name or (either TYPE ...)", node.location)
    return tuple(expect_name(t, "a type name").lower for t in node.items[1:])


def declare(table: dict[str, TypedName], entries: list[TypedName], what: str) -> None:
    for entry in entries:
        key = entry.name.text.lower()
        if key in table:
            first = table[key].name.location
            raise PDDLSemanticError(
                f"{what} '{entry.name.text}' is declared twice (first at {first})",
                entry.name.location,
            )
        table[key] = entry


def read_atom(node: SList, variables: bool) -> AtomTemplate:
    if not node.items:
        raise PDDLSyntaxError("expected an atom such as (on ?x ?y), found ()", node.location)
    head = node.items[0]
    if not isinstance(head, Token):
        raise PDDLSyntaxError("expected a predicate name, found a list", head.location)
    terms: list[str] = []
    written: list[Name] = []
    for term in node.items[1:]:
        if not isinstance(term, Token):
            raise PDDLSyntaxError(
                f"expected a name as argument of '{head.text}', found a list", term.location
            )
        if term.text.startswith("?") and not variables:
            raise PDDLSyntaxError(f"variable '{term.text}' in a ground atom", term.location)
        terms.append(term.lower)
        written.append(Name(term.text, term.location))
    return AtomTemplate(head.lower, tuple(terms), node.location, tuple(written))


def conjuncts(node: SExpr, what: str) -> Iterator[SList]:
    """The parts of a conjunction in order, nested `(and ...)` flattened and `()` skipped;
    each must be a list (`what` names it in the message)."""
    todo = [node]
    while todo:
        current = expect_list(todo.pop(), what)
        if not current.items:
            continue
        if current.head() == "and":
            todo.extend(reversed(current.items[1:]))
            continue
        yield current


CONNECTIVES = ("and", "or", "not", "imply", "exists", "forall")
# the heads of what is not an atom: in an effect, `not` of any of them is refused as such
NOT_ATOMS = frozenset((*CONNECTIVES, "when", "increase", "decrease", *UNSUPPORTED_CONSTRUCTS))
# the feature of FeatureUses each connective is a use of
CONNECTIVE_FEATURES = {"or": ("disjunction", "disjunction ('or')"),
                       "imply": ("disjunction", "implication ('imply')"),
                       "exists": ("existential", "existential quantifier ('exists')"),
                       "forall": ("universal", "universal quantifier ('forall')")}


# How deep conditions and effects may nest and, or, not, imply, exists, forall and when (an
# `and` right inside an `and` is merged into it, so it adds no level). Real domains nest a few
# levels; the limit is checked while reading, before any stage recurses, and every stage after
# the reader (negation normal form, grounding, the compiled tests, the ASP instance) handles
# this depth within Python's default recursion limit.
MAX_NESTING = 100


def _level(node: SList, depth: int) -> int:
    """The nesting level of the connective `node` inside `depth` levels, refused past
    MAX_NESTING (a deeper formula once ended in a RecursionError)."""
    level = depth + 1
    if level > MAX_NESTING:
        first = node.items[0]
        head = first.text if isinstance(first, Token) else node.head()
        raise PDDLSyntaxError(f"'{head}' nested {level} levels deep: conditions and effects "
                              f"may nest at most {MAX_NESTING}", node.location)
    return level


def _top_level(node: SExpr, depth: int) -> int:
    """The level of the parts of a condition or effect: one more if it is an `and`."""
    return _level(node, depth) if isinstance(node, SList) and node.head() == "and" else depth


def read_condition(
    node: SExpr, variables: bool, where: str, uses: FeatureUses | None = None, depth: int = 0
) -> tuple[list[LiteralTemplate], list[FormulaTemplate]]:
    """Read a condition: the literals of its top conjunction, and the conjuncts that are
    formulas (ADL); `where` ("preconditions", "goals") is for messages. Negations,
    equalities, disjunctions and quantifiers are noted in `uses`. `depth`: the levels of
    connectives around it (in a `when`)."""
    literals: list[LiteralTemplate] = []
    formulas: list[FormulaTemplate] = []
    level = _top_level(node, depth)
    for current in conjuncts(node, "a condition in parentheses"):
        part = read_formula(current, variables, where, uses, level)
        if isinstance(part, LiteralTemplate):
            literals.append(part)
        else:
            formulas.append(part)
    return literals, formulas


def _and_parts(node: SList) -> list[SExpr]:
    """The parts of an `and` with the `and`s right inside it opened up, without recursion
    (3,000 nested `and`s read as one)."""
    parts: list[SExpr] = []
    todo = list(reversed(node.items[1:]))
    while todo:
        item = todo.pop()
        if isinstance(item, SList) and item.head() == "and":
            todo.extend(reversed(item.items[1:]))
        else:
            parts.append(item)
    return parts


def read_formula(node: SExpr, variables: bool, where: str,
                 uses: FeatureUses | None = None, depth: int = 0) -> Condition:
    """A literal, or a formula of and, or, not, imply, exists, forall over literals, inside
    `depth` levels of them (see MAX_NESTING)."""
    current = expect_list(node, "a condition in parentheses")
    head = current.head()
    if head in CONNECTIVES:
        depth = _level(current, depth)
    if uses is not None and head in CONNECTIVE_FEATURES:
        uses.note(*CONNECTIVE_FEATURES[head], current.location)
    if head in ("and", "or"):
        items = _and_parts(current) if head == "and" else current.items[1:]
        parts: list[Condition] = []
        for item in items:  # a loop, not a generator: one frame per level
            parts.append(read_formula(item, variables, where, uses, depth))
        return FormulaTemplate(head, tuple(parts), current.location)
    if head == "imply":
        if len(current.items) != 3:
            raise PDDLSyntaxError("(imply ...) takes exactly two conditions", current.location)
        condition = read_formula(current.items[1], variables, where, uses, depth)
        then = read_formula(current.items[2], variables, where, uses, depth)
        return FormulaTemplate(head, (condition, then), current.location)
    if head in ("exists", "forall"):
        if len(current.items) != 3:
            raise PDDLSyntaxError(f"expected ({head} (?x - type ...) CONDITION)",
                                  current.location)
        bound = expect_list(current.items[1], "a variable list (?x - type ...)")
        params = typed_list(bound.items, "variable", variables=True, uses=uses)
        body = read_formula(current.items[2], True, where, uses, depth)
        return FormulaTemplate(head, (body,), current.location, tuple(params))
    refuse_construct(current, where)
    if head == "not":
        if len(current.items) != 2:
            raise PDDLSyntaxError("(not ...) takes exactly one atom", current.location)
        inner = expect_list(current.items[1], "an atom after not")
        if inner.head() in CONNECTIVES:
            return FormulaTemplate("not", (read_formula(inner, variables, where, uses, depth),),
                                   current.location)
        refuse_construct(inner, where)
        literal = LiteralTemplate(read_atom(inner, variables), False)
        if uses is not None:
            negative = "negative goal" if where == "goals" else "negative precondition"
            uses.note("negation", f"{negative} ('not')", current.location)
    else:
        literal = LiteralTemplate(read_atom(current, variables), True)
    if uses is not None and literal.atom.predicate == "=":
        uses.note("equality", "equality ('=')", literal.atom.location)
    return literal


def read_effect(node: SExpr, uses: FeatureUses | None = None, depth: int = 0,
                costs: list[Decimal | FunctionTerm] | None = None
                ) -> tuple[list[AtomTemplate], list[AtomTemplate], list[EffectTemplate]]:
    """Read a conjunction of effects into add and delete lists, and the when and forall
    effects (noted in `uses` as conditional effects); `depth` as for read_condition. The
    amounts of `(increase (total-cost) X)` go into `costs` (an action's top level only: where
    `costs` is None, such as inside a `when`, one is refused)."""
    add: list[AtomTemplate] = []
    delete: list[AtomTemplate] = []
    nested: list[EffectTemplate] = []
    level = _top_level(node, depth)
    for current in conjuncts(node, "an effect in parentheses"):
        head = current.head()
        if head in ("when", "forall"):
            inner_level = _level(current, level)
            if uses is not None:
                uses.note("conditional", f"conditional effect ('{head}')", current.location)
            if len(current.items) != 3:
                shape = "CONDITION" if head == "when" else "(?x - type ...)"
                raise PDDLSyntaxError(f"expected ({head} {shape} EFFECT)", current.location)
            inner_add, inner_delete, inner_nested = read_effect(current.items[2], uses,
                                                                inner_level, None)
            if head == "when":
                literals, formulas = read_condition(current.items[1], True, "conditions", uses,
                                                    inner_level)
                condition: tuple[Condition, ...] = (*literals, *formulas)
                variables: tuple[TypedName, ...] = ()
            else:
                bound = expect_list(current.items[1], "a variable list (?x - type ...)")
                variables = tuple(typed_list(bound.items, "variable", variables=True, uses=uses))
                condition = ()
            nested.append(EffectTemplate(current.location, variables, condition,
                                         tuple(inner_add), tuple(inner_delete),
                                         tuple(inner_nested)))
            continue
        if head in ("increase", "decrease"):
            target = current.items[1] if len(current.items) == 3 else None
            if isinstance(target, SList) and target.head() == TOTAL_COST:
                # :action-costs: the cost is the planner's and whynot's, not the links'
                if head == "decrease":
                    raise UnsupportedError("'(decrease (total-cost) ...)' is not supported: "
                                           "action costs only increase (total-cost)",
                                           current.location)
                if costs is None:
                    raise UnsupportedError("action costs inside 'when' or 'forall' are not "
                                           "supported: '(increase (total-cost) ...)' goes at "
                                           "the top of an action's effect", current.location)
                costs.append(read_cost(current.items[2]))
                continue
            raise UnsupportedError(
                f"numeric effects ('{head}') are not supported", current.location
            )
        refuse_construct(current, "effects")
        if head == "not":
            _level(current, level)
            if len(current.items) != 2:
                raise PDDLSyntaxError("(not ...) takes exactly one atom", current.location)
            inner = expect_list(current.items[1], "an atom after not")
            if inner.head() in NOT_ATOMS or (inner.items and isinstance(inner.items[0], SList)):
                # a delete is of one atom: without this, (not (when ..)) read as "conditional
                # effects are not supported" and (not (and (q))) as a bad argument of 'and'
                raise PDDLSyntaxError(
                    f"'not' in an effect must hold one atom, not {describe(inner)}",
                    current.location)
            delete.append(read_atom(inner, True))
        else:
            add.append(read_atom(current, True))
    return add, delete, nested


def read_cost(node: SExpr) -> Decimal | FunctionTerm:
    """The amount of `(increase (total-cost) X)`: a non-negative number, or a static function
    term `(f ?x c)` (whose values :init gives; domain.py checks its name, parse_problem that
    the values are not negative). Anything else is refused where it stands."""
    if isinstance(node, Token):
        if node.text.startswith("?"):
            raise UnsupportedError(f"'{node.text}' as an action cost: a cost is a number or a "
                                   "static function such as (road-length ?from ?to)",
                                   node.location)
        value = read_number(node, "an action cost")
        if value < 0:
            raise PDDLSemanticError(f"negative action cost {node.text}: action costs must "
                                    "not be negative", node.location)
        return value
    head = node.head()
    if head in ("+", "-", "*", "/") or not node.items or not isinstance(node.items[0], Token):
        raise UnsupportedError("an action cost must be a number or a static function such as "
                               "(road-length ?from ?to); arithmetic in costs is not supported",
                               node.location)
    if head == TOTAL_COST:
        raise UnsupportedError("(total-cost) as an action cost: a cost is a number or a static "
                               "function (one that no effect changes), and actions change "
                               "total-cost", node.location)
    return function_term(node)


def function_term(node: SList) -> FunctionTerm:
    """`(f a ?x)`, its head a name (the caller has checked): a function term, whose
    arguments are names."""
    head = node.items[0]
    assert isinstance(head, Token)
    terms = []
    for item in node.items[1:]:
        if not isinstance(item, Token):
            raise PDDLSyntaxError("expected names as a function's arguments", item.location)
        terms.append(item.lower)
    return FunctionTerm(head.lower, tuple(terms), node.location)


def read_number(token: Token, what: str) -> Decimal:
    """A number as an exact decimal: `5`, `2.01`, `1e-3`."""
    from decimal import Decimal, InvalidOperation

    try:
        value = Decimal(token.text)
    except InvalidOperation:
        raise PDDLSyntaxError(f"expected a number as {what}, found '{token.text}'",
                              token.location) from None
    if not value.is_finite():
        raise PDDLSyntaxError(f"expected a finite number as {what}, found '{token.text}'",
                              token.location)
    return value

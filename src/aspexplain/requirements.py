"""PDDL requirements and the constructs beyond what aspexplain reads.

Every requirement and construct is either supported, or refused by name where it is used:
nothing is dropped silently.
"""

from __future__ import annotations

from aspexplain.errors import PDDLSyntaxError, UnsupportedError
from aspexplain.sexpr import SList, Token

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


def read_requirements(section: SList) -> frozenset[str]:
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



def refuse_construct(node: SList) -> None:
    head = node.head()
    if head in UNSUPPORTED_CONSTRUCTS:
        raise UnsupportedError(f"{UNSUPPORTED_CONSTRUCTS[head]} is not supported", node.location)


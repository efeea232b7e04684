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
# What each refused construct is called, in the plural ("... are not supported").
UNSUPPORTED_CONSTRUCTS = {
    "or": "disjunctions ('or')",
    "imply": "implications ('imply')",
    "exists": "existential quantifiers ('exists')",
    "forall": "universal quantifiers ('forall')",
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
# Constructs that only effects have: a message about one in an effect need not say where it is.
EFFECT_CONSTRUCTS = frozenset({"when", "assign", "scale-up", "scale-down"})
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


def refuse_construct(node: SList, where: str) -> None:
    """Refuse an unsupported construct and say where it stands (`where`: "preconditions",
    "goals", "effects" or ":init"), since one construct can occur in both files."""
    head = node.head()
    if head not in UNSUPPORTED_CONSTRUCTS:
        return
    place = "" if head in EFFECT_CONSTRUCTS and where == "effects" else f" in {where}"
    raise UnsupportedError(f"{UNSUPPORTED_CONSTRUCTS[head]} are not supported{place}",
                           node.location)

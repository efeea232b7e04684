"""PDDL requirements and the constructs beyond what aspexplain reads.

Every requirement and construct is either supported, or refused by name where it is used:
nothing is dropped silently.
"""

from __future__ import annotations

from typing import NoReturn

from aspexplain.errors import Location, PDDLSyntaxError, UnsupportedError
from aspexplain.pddl.sexpr import SList, Token

SUPPORTED_REQUIREMENTS = frozenset(
    {":strips", ":typing", ":negative-preconditions", ":equality", ":action-costs",
     # design-temporal.md: durative actions, with durations from static functions only (a
     # function that an effect changes is refused where the effect stands)
     ":durative-actions", ":duration-inequalities", ":numeric-fluents", ":fluents"}
)
# The ADL requirements (design-adl.md): read where their constructs are used.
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
# The features aspexplain reads whatever :requirements says, and the requirement that declares
# each: other tools refuse a file that uses one undeclared, so such a use is warned of.
FEATURE_REQUIREMENTS = {
    "negation": ":negative-preconditions",
    "typing": ":typing",
    "equality": ":equality",
    "disjunction": ":disjunctive-preconditions",
    "existential": ":existential-preconditions",
    "universal": ":universal-preconditions",
    "conditional": ":conditional-effects",
}
IMPLIED_REQUIREMENTS = {
    ":adl": (":negative-preconditions", ":typing", ":equality", ":disjunctive-preconditions",
             ":existential-preconditions", ":universal-preconditions", ":conditional-effects"),
    ":quantified-preconditions": (":existential-preconditions", ":universal-preconditions"),
}
UNSUPPORTED_REQUIREMENTS = {
    ":object-fluents": "object fluents",
    ":continuous-effects": "continuous effects",
    ":derived-predicates": "derived predicates",
    ":timed-initial-literals": "timed initial literals",
    ":preferences": "preferences",
    ":constraints": "state trajectory constraints",
}
# What each refused construct is called, in the plural ("... are not supported"). The
# condition and effect readers take or, imply, exists, forall and when before asking here, so
# these stay refused only where they mean nothing (such as :init).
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
                "aspexplain handles STRIPS, ADL and durative actions with static durations",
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


def refuse_section(section: SList) -> NoReturn:
    """A section a file may not hold here: refused by name when it is a known feature we do
    not support (`:axioms`, ...), else as an unknown keyword."""
    head = section.head()
    if head in UNSUPPORTED_SECTIONS:
        raise UnsupportedError(f"{UNSUPPORTED_SECTIONS[head]} ('{head}') are not supported",
                               section.location)
    first = section.items[0] if section.items else None
    if not isinstance(first, Token):
        raise PDDLSyntaxError("expected a section keyword such as ':action'", section.location)
    raise PDDLSyntaxError(f"unknown section keyword '{first.text}'", section.location)


class FeatureUses:
    """Where a file first uses each of the features in FEATURE_REQUIREMENTS, and how to call it.

    The earliest place in the file counts, whatever order the reader visits the file in."""

    def __init__(self) -> None:
        self.first: dict[str, tuple[Location, str]] = {}

    def note(self, feature: str, what: str, location: Location) -> None:
        old = self.first.get(feature)
        if old is None or (location.line, location.column) < (old[0].line, old[0].column):
            self.first[feature] = (location, what)

    def warnings(self, requirements: frozenset[str], skip: frozenset[str] = frozenset()
                 ) -> tuple[list[str], frozenset[str]]:
        """One line per feature used but not declared (and not in `skip`, already warned of);
        return them and the features they name."""
        declared = set(requirements)
        for requirement in requirements:
            declared.update(IMPLIED_REQUIREMENTS.get(requirement, ()))
        named = [feature for feature, requirement in FEATURE_REQUIREMENTS.items()
                 if feature in self.first and feature not in skip
                 and requirement not in declared]
        named.sort(key=lambda f: (self.first[f][0].line, self.first[f][0].column))
        lines = [f"{self.first[f][0]}: {self.first[f][1]} without {FEATURE_REQUIREMENTS[f]} in "
                 ":requirements; aspexplain reads it, other tools refuse such files"
                 for f in named]
        return lines, frozenset(named)

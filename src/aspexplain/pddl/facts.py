"""A problem's `:init` facts, read fast: a large problem is almost all `(pred obj ...)` facts.

A fact of names only is read from its strings (`sexpr.flat_items`), with no node per name, and
each name's lower-cased key is made once and shared by every fact that uses it. Anything else,
and any fact that would need a message (a variable, an unknown predicate, a wrong number of
arguments, a refused construct), takes the general path of `pddl_forms.read_atom`, so that the
messages and their places are those of the general reader.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from aspexplain.errors import Location, PDDLSemanticError, PDDLSyntaxError, UnsupportedError
from aspexplain.pddl.forms import describe, expect_list, read_atom, read_number
from aspexplain.pddl.model import AtomTemplate, Domain, GroundLiteral, Name, TypedName
from aspexplain.pddl.requirements import UNSUPPORTED_CONSTRUCTS, refuse_construct
from aspexplain.pddl.sexpr import SList, Source, Token, flat_items, source_of

if TYPE_CHECKING:  # decimal is imported where a number is read or summed
    from decimal import Decimal

# heads that the general path must see: equality, negation and the refused constructs
_SPECIAL_HEADS = frozenset({"=", "not", *UNSUPPORTED_CONSTRUCTS})


class _Keys(dict[str, str | None]):
    """Each name as written to its lower-cased key (one string shared by every use), or to None
    for a variable; the first use of a key that is not declared (yet) is noted in `uses`."""

    def __init__(self, uses: GroundUses, source: Source | None) -> None:
        super().__init__()
        self.uses = uses
        self.source = source
        self.fact: tuple[list[str], int] = ([], 0)  # the fact being read, for a first use

    def __missing__(self, written: str) -> str | None:
        lower = written.lower()
        if lower == written:
            lower = written  # the same string: half the memory for a lower-case file
        key = None if written.startswith("?") else lower
        if key is not None and key not in self.uses.first and not self.uses.declared(key):
            names, offset = self.fact
            assert self.source is not None
            where = self.source.name_location(offset, names.index(written, 1))
            self.uses.first[key] = Name(written, where)
        self[written] = key
        return key


class GroundUses:
    """The first use, in file order, of each name in init and goal that is not declared (yet)."""

    def __init__(self, domain: Domain, objects: dict[str, TypedName]) -> None:
        self.domain = domain
        self.objects = objects
        self.first: dict[str, Name] = {}

    def declared(self, key: str) -> bool:
        return key in self.objects or key in self.domain.constants

    def note(self, atom: AtomTemplate) -> None:
        """Note the first uses of `atom`'s names (a `?variable` is no name, such as the
        variable of a quantifier in a goal)."""
        for term, written in zip(atom.terms, atom.written, strict=True):
            if term not in self.first and not term.startswith("?") and not self.declared(term):
                self.first[term] = written


def read_init(section: SList, domain: Domain, uses: GroundUses, init: list[GroundLiteral],
              unchecked: list[GroundLiteral],
              numbers: dict[tuple[str, tuple[str, ...]], Decimal] | None = None,
              places: dict[tuple[str, tuple[str, ...]], Location] | None = None) -> None:
    """Append the facts of `section` (`(:init ...)`) to `init`, and those that the problem's
    final check of predicates and arities must still see to `unchecked`; functions' values
    go into `numbers`, and where each is given into `places`."""
    arities = {key: len(p.parameters) for key, p in domain.predicates.items()}
    source = source_of(section)
    file = source.file if source else ""
    keys = _Keys(uses, source)
    key_of = keys.__getitem__
    predicates: dict[str, str] = {}
    at = Location.at
    add = init.append
    for item in flat_items(section, 1):
        if type(item) is tuple:
            names, offset = item
            if names:
                written = names[0]
                predicate = predicates.get(written)
                if predicate is None:
                    predicate = predicates.setdefault(written, written.lower())
                if predicate not in _SPECIAL_HEADS:
                    keys.fact = item
                    args = tuple(map(key_of, names[1:]))
                    if None not in args:  # else a variable, for the general path to refuse
                        literal = GroundLiteral(predicate, args, True,  # type: ignore[arg-type]
                                                at(file, source, offset))  # type: ignore[arg-type]
                        add(literal)
                        if arities.get(predicate) != len(args):
                            unchecked.append(literal)
                        continue
            assert source is not None
            item = source.node_at(offset)
        general = _general_fact(item, domain, uses, numbers, places)  # type: ignore[arg-type]
        if general is not None:
            add(general)
            unchecked.append(general)


def _general_fact(item: SList | Token, domain: Domain, uses: GroundUses,
                  numbers: dict[tuple[str, tuple[str, ...]], Decimal] | None = None,
                  places: dict[tuple[str, tuple[str, ...]], Location] | None = None
                  ) -> GroundLiteral | None:
    """One fact by the general reader; None for one that says nothing (a negative fact or the
    cost fluent). A function's value goes into `numbers` (durations from static functions)."""
    fact = expect_list(item, "an initial fact in parentheses")
    if (fact.head() == "at" and len(fact.items) == 3 and isinstance(fact.items[1], Token)
            and isinstance(fact.items[2], SList) and fact.items[1].text[:1].isdigit()):
        raise UnsupportedError("timed initial literals ('(at TIME FACT)' in :init) are not "
                               "supported", fact.location)
    if fact.head() == "=":
        # (= (total-cost) 0) under :action-costs, (= (road-length a b) 5): functions' values
        if len(fact.items) == 3 and isinstance(fact.items[1], SList):
            _check_numeric_fact(fact, fact.items[1], domain)
            function, value = fact.items[1], fact.items[2]
            if (numbers is not None and isinstance(value, Token) and function.items
                    and isinstance(function.items[0], Token)
                    and function.items[0].lower in domain.functions):
                args = tuple(a.lower for a in function.items[1:] if isinstance(a, Token))
                key = (function.items[0].lower, args)
                if len(args) != len(function.items) - 1:
                    raise PDDLSyntaxError("expected names as a function's arguments",
                                          function.location)
                if key in numbers:
                    raise PDDLSemanticError(f"'{describe(function)}' is given a value twice",
                                            fact.location)
                numbers[key] = read_number(value, "a function's value")
                if places is not None:
                    places[key] = value.location
            return None
        raise UnsupportedError("equalities in :init are not supported", fact.location)
    refuse_construct(fact, ":init")
    if fact.head() == "not":
        return None  # closed world: a negative initial fact says nothing new
    atom = read_atom(fact, variables=False)
    uses.note(atom)
    return GroundLiteral(atom.predicate, atom.terms, True, atom.location)


def _check_numeric_fact(fact: SList, function: SList, domain: Domain) -> None:
    """A numeric fact is ignored, but only where the domain gives it a meaning: without
    :functions or :action-costs other tools refuse the file, so it is a mistake here too."""
    if domain.declares_functions or ":action-costs" in domain.requirements:
        return
    shown = " ".join(item.text if isinstance(item, Token) else "(...)" for item in function.items)
    raise PDDLSemanticError(
        f"'(= ({shown}) ...)' in :init gives a function a value, but the domain declares "
        "neither :functions nor :action-costs",
        fact.location,
    )

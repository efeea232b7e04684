"""Words for facts, actions and objects: from a TOML lexicon, or default English from the names.

A lexicon (`lexicon.toml` next to the domain, or `--lexicon FILE`) looks like this:

    [objects]
    coke = "the coke"

    [predicates]
    inFridge = { true = "there being {0} in the fridge", false = "no {0} in the fridge" }

    [actions]
    Serve = "serving {0}"

`{0}`, `{1}` .. are the arguments in order, worded by `[objects]`; `{{` and `}}` write braces.
Nothing else may stand in braces: the slots are filled here, not by `str.format`, whose format
specs and field access let a lexicon crash a run or pad a phrase to hundreds of MB. Every entry
is optional; what a lexicon leaves out gets the default wording (the rules are in
`aspexplain.words.naming`; `aspexplain lexicon DOMAIN` writes them out as a starter lexicon).
A phrase is one line of plain text: line breaks, control characters (ESC, BEL, ..) and
invisible formatting characters (bidi overrides and isolates, ..) are an error, as an auto-found
lexicon could otherwise forge a paragraph or send terminal escapes; only the zero-width joiner
and non-joiner are allowed, as some scripts and emoji need them. Names match the domain
case-insensitively, so two keys of a section that differ only in case are an error. Predicates
and actions must be the domain's; objects the problem lacks are ignored, since one lexicon
beside a domain serves all of its problems.
"""

from __future__ import annotations

import codecs
import os
import re
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType
from typing import NamedTuple

from aspexplain.errors import AspexplainError, Location
from aspexplain.pddl.domain import Domain
from aspexplain.pddl.limits import DEFAULT_MAX_INPUT_MB
from aspexplain.task.model import Fact, Step
from aspexplain.task.sources import read_limited
from aspexplain.words.naming import action_template, object_words, predicate_template, words
from aspexplain.words.toml_places import locate

LEXICON_NAME = "lexicon.toml"
SECTIONS = ("objects", "predicates", "actions")
KINDS = {"objects": "object", "predicates": "predicate", "actions": "action"}


class LexiconError(AspexplainError):
    """A lexicon that cannot be read, or does not fit the domain."""


def words_of(name: str) -> str:
    """`inFridge` -> `in fridge`, `pick-up` -> `pick up`, `AT_ROBOT` -> `at robot`."""
    return " ".join(words(name))


_NOTHING: Mapping[str, str] = MappingProxyType({})


class Lexicon(NamedTuple):
    """Phrases by lower-cased name; an empty lexicon words everything by default."""

    # the defaults are shared by every Lexicon() and never written: load_lexicon fills its own
    objects: Mapping[str, str] = _NOTHING
    true_phrases: Mapping[str, str] = _NOTHING
    false_phrases: Mapping[str, str] = _NOTHING
    actions: Mapping[str, str] = _NOTHING

    def object(self, name: str) -> str:
        return self.objects.get(name.lower()) or object_words(name)

    def fact(self, fact: Fact) -> str:
        atom = fact.atom
        args = [self.object(a) for a in atom.args]
        phrases = self.true_phrases if fact.positive else self.false_phrases
        template = phrases.get(atom.predicate.lower())
        if template is not None:
            return fill(template, args)
        positive = self.true_phrases.get(atom.predicate.lower())
        if positive is not None:
            wording = fill(positive, args)
            return wording if fact.positive else f"not {wording}"
        return fill(predicate_template(atom.predicate, len(args), fact.positive), args)

    def action(self, step: Step) -> str:
        args = [self.object(a) for a in step.args]
        template = self.actions.get(step.action.lower())
        if template is not None:
            return fill(template, args)
        return fill(action_template(step.action, len(args)), args)


# What a phrase may hold besides text: `{{`, `}}` and plain argument slots `{N}`.
_PIECE = re.compile(r"\{\{|\}\}|\{([0-9]+)\}")
# The same, and a lone brace, which starts or ends something else (a bad slot).
_BRACE = re.compile(r"\{\{|\}\}|\{([0-9]+)\}|[{}]")
# Longer slot numbers are out of range for any action; int() would refuse thousands of digits.
_MAX_DIGITS = 9


def _slot_index(digits: str) -> int:
    return int(digits) if len(digits) <= _MAX_DIGITS else 10**_MAX_DIGITS


def fill(template: str, args: list[str]) -> str:
    """Put the arguments into a phrase's `{N}` slots and unescape `{{`, `}}`.

    Done by hand rather than by `str.format`, so no format spec, conversion or field access is
    reachable from a lexicon: they used to crash the run or pad a phrase to hundreds of MB. A
    checked phrase has no slot beyond `args`; any other is left as written.
    """

    def piece(match: re.Match[str]) -> str:
        if match.group(1) is None:
            return match.group(0)[0]
        index = _slot_index(match.group(1))
        return args[index] if index < len(args) else match.group(0)

    return _PIECE.sub(piece, template)


def _shown(text: str, limit: int = 60) -> str:
    """Text for a one-line message: control characters escaped, long text cut."""
    if len(text) > limit:
        text = text[: limit - 3] + "..."
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def _shown_slot(slot: str) -> str:
    """A slot for a message, braces kept when it is cut: `{99999...}`."""
    return "{" + _shown(slot[1:-1]) + "}"


def _closing(text: str, start: int) -> int | None:
    """The end of the braced span opened at `start`, counting nested braces; None if unclosed."""
    depth = 0
    for index in range(start, len(text)):
        if text[index] == "{":
            depth += 1
        elif text[index] == "}":
            depth -= 1
            if depth == 0:
                return index + 1
    return None


class _EntryError(Exception):
    """A bad entry; `where` is the part of it (a predicate's `true`/`false`) to point at, and
    `phrase`, `index` the phrase and the place in it of the bad character, if there is one."""

    def __init__(self, message: str, *where: str, phrase: str | None = None,
                 index: int = 0) -> None:
        super().__init__(message)
        self.message = message
        self.where = where
        self.phrase = phrase
        self.index = index


# Characters of Unicode's Cf (format) category that are allowed in a phrase: the zero-width
# non-joiner and joiner, which Persian, Indic scripts and emoji sequences need; they cannot
# reorder text or reach the terminal.
_JOINERS = frozenset("\u200c\u200d")
# Names for the control characters (Cc) most likely met; Unicode gives them none.
_CONTROL_NAMES = {"\t": "tab", "\a": "bell", "\b": "backspace", "\x1b": "escape",
                  "\x7f": "delete", "\0": "null"}


def _not_text(value: str) -> tuple[int, str] | None:
    """The first character of `value` that a one-line phrase must not hold, with what it is.

    Line breaks (of any kind Unicode has), control characters (Cc: ESC starts terminal escapes,
    CR overwrites a line) and invisible formatting characters (Cf: bidi overrides and isolates
    show text other than what is written) are refused; spaces of any width are text.
    """
    if value.isprintable():  # the usual case, and no character below is printable
        return None
    import unicodedata  # here, not at the top: only a phrase with an odd character needs it

    for index, char in enumerate(value):
        if char.isprintable() or char in _JOINERS:
            continue
        category = unicodedata.category(char)
        code = f"U+{ord(char):04X}"
        if category in ("Zl", "Zp") or char in "\n\r\v\f\x85":
            return index, f"a line break ({code})"
        if category == "Cc":
            name = _CONTROL_NAMES.get(char)
            return index, f"a control character ({code}{', ' + name if name else ''})"
        if category == "Cf":
            name = unicodedata.name(char, "").lower()
            return index, f"an invisible formatting character ({code}{', ' + name if name else ''})"
    return None


def check_phrase(value: object, arity: int, what: str, *where: str) -> str:
    """A phrase with text and plain `{0}` .. `{arity-1}` slots only, else an `_EntryError`."""
    if not isinstance(value, str):
        raise _EntryError(f"{what} must be a string", *where)
    odd = _not_text(value)
    if odd is not None:
        raise _EntryError(f"{what} has {odd[1]}; a phrase is one line of plain text", *where,
                          phrase=value, index=odd[0])
    if not value.strip():
        raise _EntryError(f"{what} is empty; give a phrase or leave the entry out", *where)
    for match in _BRACE.finditer(value):
        token = match.group(0)
        if token in ("{{", "}}"):
            continue
        if match.group(1) is not None:
            if _slot_index(match.group(1)) >= arity:
                allowed = ", ".join(f"{{{i}}}" for i in range(arity)) or "none"
                raise _EntryError(f"{what} uses slot {_shown_slot(token)}, but it has {arity} "
                                  f"argument(s) (slots: {allowed})", *where)
            continue
        if token == "}":
            raise _EntryError(f"{what} has a '}}' without its '{{' (write }}}} for a brace)",
                              *where)
        end = _closing(value, match.start())
        if end is None:
            raise _EntryError(f"{what} has a '{{' without its '}}' (write {{{{ for a brace)",
                              *where)
        slot = _shown_slot(value[match.start():end])
        raise _EntryError(f"{what} has slot {slot}; slots are plain argument numbers "
                          "{0}, {1} .. (write {{ and }} for literal braces)",
                          *where)
    return value


def _read_text(path: Path, max_mb: float) -> str:
    """The lexicon's text, with the PDDL reader's one-line messages for a file that is not text.

    A UTF-8 byte order mark is skipped, as editors on Windows write one and the PDDL reader
    accepts it; positions in messages then count from after it, as an editor shows them.
    """
    file = str(path)
    try:
        data = read_limited(path, max_mb, LexiconError)  # bounded, as the inputs are
    except FileNotFoundError:
        raise LexiconError("no such file", Location(file)) from None
    except OSError as error:
        if isinstance(error, IsADirectoryError) or os.path.isdir(path):  # never raises
            raise LexiconError("is a directory, expected a file", Location(file)) from None
        raise LexiconError(f"cannot be read: {error.strerror or error}", Location(file)) from None
    if b"\0" in data:
        raise LexiconError("is a binary file, expected text", Location(file))
    data = data.removeprefix(codecs.BOM_UTF8)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        before = data[: error.start]
        line = before.count(b"\n") + 1
        column = error.start - (before.rfind(b"\n") + 1) + 1
        raise LexiconError("is not UTF-8 text", Location(file, line, column)) from None


def load_lexicon(path: Path, domain: Domain, objects: dict[str, str],
                 max_mb: float = DEFAULT_MAX_INPUT_MB) -> Lexicon:
    """Read and check a lexicon against the domain; `objects` (lower -> name) are the problem's
    objects and the domain's constants, the only ones whose entries are kept. A lexicon over
    `max_mb` (the inputs' limit) is refused, as an input would be."""
    file = str(path)
    text = _read_text(path, max_mb)
    import tomllib  # here, not at the top: explaining without a lexicon file never reads TOML

    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        match = re.search(r"\(at line (\d+), column (\d+)\)", str(error))
        message = re.sub(r"\s*\(at line \d+, column \d+\)", "", str(error))
        location = (Location(file, int(match.group(1)), int(match.group(2))) if match
                    else Location(file))
        raise LexiconError(f"not valid TOML: {message}", location) from None
    except RecursionError:  # tomllib recurses once per nested array or inline table
        raise LexiconError("not valid TOML: nested too deeply", Location(file)) from None
    # the lexicon's tables, filled by _add_entry, by section (predicates: true and false)
    tables: dict[str, dict[str, str]] = {"objects": {}, "true": {}, "false": {}, "actions": {}}
    for section, entries in data.items():
        if section not in SECTIONS:
            raise LexiconError(f"unknown section '{_shown(section)}' (expected one of: "
                               f"{', '.join(SECTIONS)})", locate(text, file, (section,)))
        if not isinstance(entries, dict):
            raise LexiconError(f"'{section}' must be a table", locate(text, file, (section,)))
        seen: dict[str, str] = {}
        for key, value in entries.items():
            try:
                first = seen.setdefault(key.lower(), key)
                if first != key:
                    raise _EntryError(f"{KINDS[section]} '{_shown(key)}' is also given as "
                                      f"'{_shown(first)}' (names match case-insensitively)")
                _add_entry(tables, section, key, value, domain, objects)
            except _EntryError as error:
                place = locate(text, file, (section, key, *error.where), error.phrase,
                                error.index)
                raise LexiconError(error.message, place) from None
    return Lexicon(tables["objects"], tables["true"], tables["false"], tables["actions"])


def _add_entry(tables: dict[str, dict[str, str]], section: str, key: str, value: object,
               domain: Domain, objects: dict[str, str]) -> None:
    name, shown = key.lower(), _shown(key)
    if section == "objects":
        # Objects have no slots; filling unescapes `{{` and `}}` once, here. The phrase is
        # checked even for an object this problem lacks: the lexicon beside a domain serves all
        # of its problems, so such an object is ignored, not an error, but a bad phrase still is.
        phrase = fill(check_phrase(value, 0, f"object '{shown}'"), [])
        if name in objects:
            tables["objects"][name] = phrase
    elif section == "actions":
        if name not in domain.actions:
            raise _EntryError(f"unknown action '{shown}'")
        arity = len(domain.actions[name].parameters)
        tables["actions"][name] = check_phrase(value, arity, f"action '{shown}'")
    else:
        if name not in domain.predicates:
            raise _EntryError(f"unknown predicate '{shown}'")
        arity = len(domain.predicates[name].parameters)
        if not isinstance(value, dict):
            raise _EntryError(f"predicate '{shown}' needs {{ true = \"..\", false = \"..\" }}")
        for polarity, template in value.items():
            if polarity not in ("true", "false"):
                raise _EntryError(f"predicate '{shown}' has unknown key '{_shown(polarity)}' "
                                  "(expected true, false)", polarity)
            tables[polarity][name] = check_phrase(
                template, arity, f"predicate '{shown}' ({polarity})", polarity)

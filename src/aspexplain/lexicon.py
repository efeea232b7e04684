"""Words for facts, actions and objects: from a TOML lexicon, or default English from the names.

A lexicon (`lexicon.toml` next to the domain, or `--lexicon FILE`) looks like this:

    [objects]
    coke = "the coke"

    [predicates]
    inFridge = { true = "there being {0} in the fridge", false = "no {0} in the fridge" }

    [actions]
    Serve = "serving {0}"

`{0}`, `{1}` .. are the arguments in order, worded by `[objects]`. Every entry is optional; what
a lexicon leaves out gets the default wording. Names match the domain case-insensitively.
"""

from __future__ import annotations

import codecs
import re
import string
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from aspexplain.errors import AspexplainError, Location
from aspexplain.pddl import Domain
from aspexplain.task import Atom, Fact, Step

LEXICON_NAME = "lexicon.toml"
SECTIONS = ("objects", "predicates", "actions")


class LexiconError(AspexplainError):
    """A lexicon that cannot be read, or does not fit the domain."""


def words_of(name: str) -> str:
    """`inFridge` -> `in fridge`, `pick-up` -> `pick up`, `at_robot` -> `at robot`."""
    spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])|[-_]+", " ", name)
    return " ".join(part if part.isupper() and len(part) > 1 else part.lower()
                    for part in spaced.split())


@dataclass(frozen=True)
class Lexicon:
    """Phrases by lower-cased name; an empty lexicon words everything by default."""

    objects: dict[str, str] = field(default_factory=dict)
    true_phrases: dict[str, str] = field(default_factory=dict)
    false_phrases: dict[str, str] = field(default_factory=dict)
    actions: dict[str, str] = field(default_factory=dict)

    def object(self, name: str) -> str:
        return self.objects.get(name.lower(), name)

    def fact(self, fact: Fact) -> str:
        atom = fact.atom
        args = [self.object(a) for a in atom.args]
        phrases = self.true_phrases if fact.positive else self.false_phrases
        template = phrases.get(atom.predicate.lower())
        if template is not None:
            return template.format(*args)
        positive = self.true_phrases.get(atom.predicate.lower())
        wording = positive.format(*args) if positive is not None else _default_atom(atom, args)
        return wording if fact.positive else f"not {wording}"

    def action(self, step: Step) -> str:
        args = [self.object(a) for a in step.args]
        template = self.actions.get(step.action.lower())
        if template is not None:
            return template.format(*args)
        return " ".join([words_of(step.action), *args])


def _default_atom(atom: Atom, args: list[str]) -> str:
    """`(inFridge coke)` -> `coke in fridge`, `(on a b)` -> `a on b`, `(handempty)` as is."""
    if not args:
        return words_of(atom.predicate)
    return " ".join([args[0], words_of(atom.predicate), *args[1:]])


def _key_location(text: str, file: str, section: str, key: str) -> Location:
    """Where a key stands in the TOML text, for messages (tomllib keeps no positions)."""
    lines = text.splitlines()
    key_pattern = re.compile(rf'^\s*(?:"{re.escape(key)}"|{re.escape(key)})\s*[=.]')
    in_section = False
    for number, line in enumerate(lines, start=1):
        header = re.match(r"^\s*\[([^\]]+)\]", line)
        if header:
            parts = [p.strip().strip('"') for p in header.group(1).split(".")]
            in_section = parts[0] == section
            if in_section and len(parts) > 1 and parts[1] == key:
                return Location(file, number, 1)
            if parts == [key] and not section:
                return Location(file, number, 1)
            continue
        if (in_section or not section) and key_pattern.match(line):
            return Location(file, number, line.index(key.strip('"')) + 1)
    return Location(file)


def _slots(template: str, what: str) -> list[str]:
    try:
        return [name for _, name, _, _ in string.Formatter().parse(template) if name is not None]
    except ValueError as error:
        raise ValueError(f"{what} has a bad slot ({error})") from None


def _check_template(template: object, arity: int, what: str) -> str:
    if not isinstance(template, str):
        raise ValueError(f"{what} must be a string")
    for slot in _slots(template, what):
        if not slot.isdigit():
            raise ValueError(f"{what} has slot {{{slot}}}; slots are argument numbers "
                             "{0}, {1} ..")
        if int(slot) >= arity:
            allowed = ", ".join(f"{{{i}}}" for i in range(arity)) or "none"
            raise ValueError(f"{what} uses slot {{{slot}}}, but it has {arity} argument(s) "
                             f"(slots: {allowed})")
    return template


def _read_text(path: Path) -> str:
    """The lexicon's text, with the PDDL reader's one-line messages for a file that is not text.

    A UTF-8 byte order mark is skipped, as editors on Windows write one and the PDDL reader
    accepts it; positions in messages then count from after it, as an editor shows them.
    """
    file = str(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise LexiconError("no such file", Location(file)) from None
    except OSError as error:
        if isinstance(error, IsADirectoryError) or path.is_dir():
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


def load_lexicon(path: Path, domain: Domain, objects: dict[str, str]) -> Lexicon:
    """Read and check a lexicon against the domain and the problem's objects (lower -> name)."""
    file = str(path)
    text = _read_text(path)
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
    lexicon = Lexicon()
    for section, entries in data.items():
        if section not in SECTIONS:
            raise LexiconError(f"unknown section '{section}' (expected one of: "
                               f"{', '.join(SECTIONS)})", _key_location(text, file, "", section))
        if not isinstance(entries, dict):
            raise LexiconError(f"'{section}' must be a table",
                               _key_location(text, file, "", section))
        for key, value in entries.items():
            where = _key_location(text, file, section, key)
            try:
                _add_entry(lexicon, section, key, value, domain, objects)
            except ValueError as error:
                raise LexiconError(str(error), where) from None
    return lexicon


def _add_entry(lexicon: Lexicon, section: str, key: str, value: object, domain: Domain,
               objects: dict[str, str]) -> None:
    name = key.lower()
    if section == "objects":
        if name not in objects:
            raise ValueError(f"unknown object '{key}'")
        lexicon.objects[name] = _check_template(value, 0, f"object '{key}'")
    elif section == "actions":
        if name not in domain.actions:
            raise ValueError(f"unknown action '{key}'")
        arity = len(domain.actions[name].parameters)
        lexicon.actions[name] = _check_template(value, arity, f"action '{key}'")
    else:
        if name not in domain.predicates:
            raise ValueError(f"unknown predicate '{key}'")
        arity = len(domain.predicates[name].parameters)
        if not isinstance(value, dict):
            raise ValueError(f"predicate '{key}' needs {{ true = \"..\", false = \"..\" }}")
        for polarity, template in value.items():
            if polarity not in ("true", "false"):
                raise ValueError(f"predicate '{key}' has unknown key '{polarity}' "
                                 "(expected true, false)")
            phrases = lexicon.true_phrases if polarity == "true" else lexicon.false_phrases
            phrases[name] = _check_template(template, arity, f"predicate '{key}' ({polarity})")

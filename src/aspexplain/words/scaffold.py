"""A starter lexicon: the default wording of a domain (and problem) written out as lexicon.toml.

`aspexplain lexicon DOMAIN [PROBLEM]` prints it. Every entry holds the phrase that
`aspexplain.words.naming` gives anyway, so the file changes nothing until a person edits it, and
loading it unchanged words every explanation byte for byte as no lexicon does.
"""

from __future__ import annotations

import json
import re

from aspexplain.pddl.domain import Domain, Problem
from aspexplain.pddl.model import TOTAL_COST, TypedName
from aspexplain.words.naming import action_template, object_words, predicate_template

_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")

_HEADER = """\
# Starter lexicon for the domain '{domain}', written by `aspexplain lexicon`.
# Every phrase below is the default wording, so this file changes nothing until you edit it:
# save it as lexicon.toml beside domain.pddl (or pass --lexicon FILE) and reword what reads
# badly. {{0}}, {{1}} .. are the arguments in order; write {{{{ and }}}} for literal braces.
# An entry you delete keeps its default wording.
"""


def _key(name: str) -> str:
    return name if _BARE_KEY.fullmatch(name) else json.dumps(name, ensure_ascii=False)


def _string(text: str) -> str:
    """A TOML basic string: JSON's escapes are TOML's (\\", \\\\, \\n, \\uXXXX)."""
    return json.dumps(text, ensure_ascii=False)


def _signature(name: str, parameters: tuple[TypedName, ...]) -> str:
    """`# (on ?x ?y)`, with types where the domain gives them: `?r - rover`."""
    terms = []
    for parameter in parameters:
        types = [t for t in parameter.types if t != "object"]
        if not types:
            terms.append(parameter.name.text)
        elif len(types) == 1:
            terms.append(f"{parameter.name.text} - {types[0]}")
        else:
            terms.append(f"{parameter.name.text} - (either {' '.join(types)})")
    return "# (" + " ".join([name, *terms]) + ")"


def starter_lexicon(domain: Domain, problem: Problem | None = None) -> str:
    """The commented lexicon.toml of the default phrases; objects only with a problem (and
    the domain's constants, which every problem shares)."""
    lines = [_HEADER.format(domain=domain.name)]
    objects = {**domain.constants, **(problem.objects if problem else {})}
    if objects:
        lines += ["[objects]", "# how each object is named"]
        for entry in sorted(objects.values(), key=lambda e: e.name.text.lower()):
            phrase = object_words(entry.name.text).replace("{", "{{").replace("}", "}}")
            lines.append(f"{_key(entry.name.text)} = {_string(phrase)}")
        lines.append("")
    lines += ["[predicates]", "# a phrase for each fact when it holds (true) and when not (false)"]
    for predicate in sorted(domain.predicates.values(), key=lambda p: p.name.text.lower()):
        name, arity = predicate.name.text, len(predicate.parameters)
        if name.lower() == TOTAL_COST:
            continue
        lines.append(_signature(name, predicate.parameters))
        lines.append(f"{_key(name)} = {{ true = {_string(predicate_template(name, arity))}, "
                     f"false = {_string(predicate_template(name, arity, False))} }}")
    lines += ["", "[actions]", "# a gerund phrase for each action: \"serving {0}\""]
    for action in sorted(domain.actions.values(), key=lambda a: a.name.text.lower()):
        name = action.name.text
        lines.append(_signature(name, action.parameters))
        lines.append(f"{_key(name)} = {_string(action_template(name, len(action.parameters)))}")
    return "\n".join(lines) + "\n"

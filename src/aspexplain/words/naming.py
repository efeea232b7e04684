"""Default English from PDDL names, for everything a lexicon leaves out.

The rules, in order (each a phrase template with `{0}`, `{1}` .. slots, as a lexicon's):

- Words: camelCase, kebab-case and snake_case split into words (`RefillFridge` -> `refill
  fridge`, `drive-truck` -> `drive truck`); a name that is all upper case is lower-cased
  (`INFRIDGE` -> `infridge`), elsewhere an upper-case part stays (`openURL` -> `open URL`).
  A name of separators only (`_`, `__`, `-_`), which the reader accepts as any other, is one
  word as written, so that every name the reader takes is worded.
  A lower-case word glued to a leading "on", "in" or "at" (`ontable`, `INFRIDGE`) is split
  (`on table`, `in fridge`) when at least five letters follow and it ends neither in "-ed" nor
  in "-ing" (`attached`, `incoming` stay).
- Objects: their words, unchanged but for the case rule (`B` -> `b`, `rover1` -> `rover1`).
- Actions: the first word as a gerund, by simple English morphology (serve -> serving, get ->
  getting, stack -> stacking, tie -> tying), then the other words, then the arguments:
  `pick-up b` -> `picking up b`. A name that is only a particle (`up`, `down`) is a move:
  `going up`.
- Facts, by arity and by the predicate's words (negation puts "not" where it reads):
  - no argument: after a leading preposition or participle, "being" or "having" (`inLab` ->
    `being in lab`, `servedDrink` -> `having served drink`); before an inner preposition or a
    last adjective, "being" (`chairInOffice` -> `chair being in office`, `labOpen` -> `lab
    being open`), or before a last participle (`soundProtected` -> `being sound protected`);
    else the words (`handempty`, `not handempty`);
  - "have .."/"has ..": `{0} having ..` (`r1 having rock analysis w1`); "can ..":
    `{0} being able to ..`;
  - one word ending in "-ing", or a common verb (carry, hold, contain ..): the verb before its
    arguments (`holding b`, `not holding b`, `carrying ball1 left`); a first word in "-ing"
    before the rest (`going_up p1` -> `p1 going up`);
  - a leading "is" is dropped (`is-depot` as `depot`);
  - one argument: a lone preposition puts whoever acts there (`at p1` -> `being at p1`);
    otherwise `{0} being ..` (`coke being served`, `a being clear`, `coke not being
    served`), with "a"/"an" before a one-word noun (`p1 being a package`); "at X" reads as
    X located at the argument (`at-robby rooma` -> `robby being at rooma`), as IPC names
    it, and so does a name ending in a preposition (`lift-at f1` -> `lift being at f1`);
  - two arguments, nouns: `the origin of p1 being f1`; a verb in "-s": `c1 supports m1`;
    "at X": `{0} being at {1}` (`at_lander ?x ?y`: X names the first argument's type);
  - otherwise `{0} being .. {1} ..` (`r1 being at l1`, `a being on b`, `c being in city d`).

Whether a word is a noun is guessed: not a preposition, not a participle or common adjective
(`-ed`, `-en`, `-able`, `-ible`, `-ful`, `-less`, `-ous`, `-ive`, and a short list such as
clear, free, empty, full). The guesses are only defaults: `aspexplain lexicon` writes them out
for a person to correct.
"""

from __future__ import annotations

import re
from functools import lru_cache

PREPOSITIONS = frozenset((
    "at", "on", "in", "into", "onto", "under", "above", "below", "over", "near", "inside",
    "outside", "behind", "beside", "between", "from", "to", "of", "with", "by", "off", "up",
    "down", "for", "through", "across", "along", "against", "within", "without", "around",
    "before", "after", "beyond", "toward", "towards", "upon"))
ADJECTIVES = frozenset((
    "clear", "free", "empty", "full", "open", "busy", "ready", "idle", "safe", "dirty", "clean",
    "dry", "wet", "hot", "cold", "alive", "dead", "visible", "available", "adjacent", "alone",
    "heavy", "light", "low", "high", "new", "old", "same", "different"))
_ADJECTIVE_ENDINGS = ("ed", "en", "able", "ible", "ful", "less", "ous", "ive")
_VOWELS = "aeiou"
_BASE_FORMS = {"has": "have", "does": "do", "goes": "go"}  # "does not have", not "ha"
# a word glued to a leading preposition (ontable, infridge), as IPC domains often have
_GLUED = re.compile(r"(on|in|at)([a-z]{5,})")
# verbs whose fact reads best as the verb before its arguments (`carry ball1 left` -> `carrying
# ball1 left`), as one-word "-ing" names do (`holding b`)
VERBS = frozenset(("carry", "hold", "contain", "support", "need", "own", "reach", "touch",
                   "cover", "connect", "use", "wear", "grip", "grasp"))


def words(name: str) -> list[str]:
    """`inFridge` -> [in, fridge], `pick-up` -> [pick, up], `AT_ROBOT` -> [at, robot]."""
    if name.isupper():
        name = name.lower()
    spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])|[-_]+", " ", name)
    result = []
    for part in spaced.split():
        if not (part.isupper() and len(part) > 1):
            part = part.lower()
        glued = _GLUED.fullmatch(part)
        if glued and not part.endswith(("ed", "ing")):
            result += [glued.group(1), glued.group(2)]
        else:
            result.append(part)
    return result or [name]  # `_` has no word between its separators: it is its own


def object_words(name: str) -> str:
    """An object as it reads: `B` -> `b`, `rover1` as is."""
    return name.lower() if name.isupper() else name


def _escape(text: str) -> str:
    return text.replace("{", "{{").replace("}", "}}")


def _slots(start: int, stop: int) -> list[str]:
    return [f"{{{i}}}" for i in range(start, stop)]


def is_gerund(word: str) -> bool:
    """`holding`, `toggling`, not `bring` or `sing`: a vowel before the "-ing"."""
    return word.isalpha() and word.endswith("ing") and any(c in _VOWELS for c in word[:-3])


def gerund(verb: str) -> str:
    """serve -> serving, get -> getting, stack -> stacking, tie -> tying, see -> seeing."""
    if is_gerund(verb) or not verb.isalpha() or not verb.islower():
        return verb
    if verb.endswith("ie"):
        return verb[:-2] + "ying"
    if verb.endswith("e") and not verb.endswith(("ee", "oe", "ye")) and len(verb) > 2:
        return verb[:-1] + "ing"
    vowel_groups = re.findall(f"[{_VOWELS}]+", verb)
    if (len(verb) >= 3 and len(vowel_groups) == 1 and verb[-1] not in _VOWELS + "wxy"
            and verb[-2] in _VOWELS and verb[-3] not in _VOWELS):
        return verb + verb[-1] + "ing"  # one short syllable: get, stop, drop, put
    return verb + "ing"


@lru_cache(maxsize=4096)  # a plan words the same few names thousands of times
def action_template(name: str, arity: int) -> str:
    """`drive-truck` with 3 parameters -> `driving truck {0} {1} {2}`."""
    parts = words(name)
    if len(parts) == 1 and parts[0] in PREPOSITIONS:
        parts = ["going", *parts]
    else:
        parts = [gerund(parts[0]), *parts[1:]]
    return " ".join([_escape(" ".join(parts)), *_slots(0, arity)])


def _is_noun(word: str) -> bool:
    return (word.isalpha() and word not in PREPOSITIONS and word not in ADJECTIVES
            and word not in ("no", "not", "non", "all", "some", "any")
            and not word.endswith(_ADJECTIVE_ENDINGS) and not is_gerund(word))


def _article(word: str) -> str:
    return "an" if word[0] in _VOWELS else "a"


def _nullary(parts: list[str], positive: bool) -> str:
    """A fact without arguments: `inLab` -> `being in lab`, `servedDrink` -> `having served
    drink`, `chairInOffice` -> `chair being in office`, `labOpen` -> `lab being open`."""
    text = _escape(" ".join(parts))
    being = "being" if positive else "not being"
    if len(parts) > 1:
        if parts[0] in PREPOSITIONS:
            return f"{being} {text}"
        if parts[0].endswith("ed") and parts[0].isalpha():
            return f"{'having' if positive else 'not having'} {text}"
        inner = [i for i, part in enumerate(parts) if i and part in PREPOSITIONS]
        if inner or parts[-1] in ADJECTIVES:
            split = inner[0] if inner else len(parts) - 1
            return f"{_escape(' '.join(parts[:split]))} {being} {_escape(' '.join(parts[split:]))}"
        if parts[-1].endswith(_ADJECTIVE_ENDINGS):
            return f"{being} {text}"
    return text if positive else f"not {text}"


@lru_cache(maxsize=4096)
def predicate_template(name: str, arity: int, positive: bool = True) -> str:
    """A fact's default phrase: `served` 1 -> `{0} being served` (`{0} not being served`)."""
    parts = words(name)
    if parts[0] in ("is", "are") and len(parts) > 1:  # `is-depot` reads as `depot`
        parts = parts[1:]
    text = " ".join(parts)
    shown = _escape(text)
    rest = " ".join(_slots(1, arity))
    after = f" {rest}" if rest else ""
    if arity == 0:
        return _nullary(parts, positive)
    being = "being" if positive else "not being"
    if parts[0] in ("have", "has") and len(parts) > 1:
        having = "having" if positive else "not having"
        return f"{{0}} {having} {_escape(' '.join(parts[1:]))}{after}"
    if parts[0] == "can" and len(parts) > 1:
        return f"{{0}} {being} able to {_escape(' '.join(parts[1:]))}{after}"
    if len(parts) == 1 and (is_gerund(text) or text in VERBS):
        phrase = " ".join([gerund(text), *_slots(0, arity)])
        return phrase if positive else f"not {phrase}"
    if len(parts) > 1 and is_gerund(parts[0]):
        return f"{{0}} {'' if positive else 'not '}{shown}{after}"
    if arity == 1 and text in PREPOSITIONS:  # `at ?p`: whoever acts is at {0}
        return f"{being} {text} {{0}}"
    if parts[0] == "at" and len(parts) > 1 and arity <= 2:
        if arity == 1:
            return f"{_escape(' '.join(parts[1:]))} {being} at {{0}}"
        return f"{{0}} {being} at {{1}}"  # `at_lander ?x ?y`: the rest names {0}'s type
    if arity == 1 and len(parts) > 1 and parts[-1] in PREPOSITIONS and parts[0] not in PREPOSITIONS:
        return f"{_escape(' '.join(parts[:-1]))} {being} {parts[-1]} {{0}}"
    if len(parts) == 1 and _is_noun(text):
        if arity == 1:
            return f"{{0}} {being} {_article(text)} {shown}"
        if (arity == 2 and len(text) >= 3 and text.endswith("s")
                and not text.endswith(("ss", "us", "is"))):  # `owns ?a ?b`, not `s` or `is`
            base = _BASE_FORMS.get(text, shown[:-1])
            verb = shown if positive else f"does not {base}"
            return f"{{0}} {verb} {{1}}"
    if arity == 2 and all(_is_noun(part) for part in parts):
        return f"the {shown} of {{0}} {being} {{1}}"
    return f"{{0}} {being} {shown}{after}"

"""Default English from PDDL names, for everything a lexicon leaves out.

The aims (issue 23): every fact phrase has a subject, reads as a state and never as its action,
splits its name into real words and places a second argument with a preposition or "of"; and
a fact inside a list of "-ing" phrases uses the "-ing" form too ("camera0 supporting high_res",
not "camera0 supports high_res"). The rules, in order (each a phrase template with `{0}`, `{1}`
.. slots, as a lexicon's):

- Words: camelCase, kebab-case and snake_case split into words (`RefillFridge` -> `refill
  fridge`, `drive-truck` -> `drive truck`); a name that is all upper case is lower-cased
  (`INFRIDGE` -> `infridge`), elsewhere an upper-case part stays (`openURL` -> `open URL`).
  A name of separators only (`_`, `__`, `-_`), which the reader accepts as any other, is one
  word as written, so that every name the reader takes is worded.
  A lower-case part glued from several words is split: first by the table GLUED of the glued
  names IPC domains use (`handempty` -> `hand empty`, `takeoff` -> `take off`, `ontable` ->
  `on table`); a part in KNOWN (`instrument`, `includes`, `attendant`: words that merely start
  like a preposition) or shorter than nine letters, or ending as one English word does
  (`-tion`, `-ment`, `-ated` ..) is a word; any other (`objscheduled`) is split by wordninja,
  loaded only then (see `_segment` for why a library and why this one).
- Objects: their words, unchanged but for the case rule (`B` -> `b`, `rover1` -> `rover1`).
- Actions: the first word as a gerund, by simple English morphology (serve -> serving, get ->
  getting, stack -> stacking, tie -> tying), then the other words, then the arguments:
  `pick-up b` -> `picking up b`, `takeoff` -> `taking off`. A name that is only a particle
  (`up`, `down`) is a move: `going up`; a name led by a noun of NOT_VERBS is a move when a
  direction follows (`base-left` -> `moving base left`) and is "done" otherwise (`wmic` ->
  `doing wmic`); a leading adverb goes last (`ClosePassby` -> `passing by closely`).
- Facts, by the predicate's words (negation puts "not" after the subject, and a name that is
  itself negative, `not-pushing`, `no-access`, is worded positively and flipped, so no phrase
  says "not being no access"). Abbreviations of ABBREVIATIONS are written out (`destin` ->
  `destination`), a leading "is" and caldera's leading "prop" are dropped:
  - no argument: a noun is there or not (`violation` -> `there being a violation`, `there
    being no violation`); a noun then a state has the noun as subject (`handempty` -> `the
    hand being empty`, `chairInOffice` -> `the chair being in the office`, `objscheduled` ->
    `the object being scheduled`); a participle then a noun, the noun (`servedDrink` -> `the
    drink having been served`); a place, a verb or "has" the robot's, as in counterfactual.py
    (`inLab` -> `the robot being in the lab`, `moving` -> `the robot moving`, `has-block` ->
    `the robot having a block`); a lone state reads with "it" (`open` -> `it being open`);
  - "have .."/"has ..": `{0} having a .. of {1}` (`r1 having a rock analysis of w1`), but a
    value noun takes its value directly (`has-type` -> `{0} having type {1}`); "can ..":
    `{0} being able to ..`, with a move from `{1}` to `{2}` (`can_traverse`);
  - an "-ing" word leads: with one argument the argument is what is acted on (`holding b` ->
    `b being held`, `painting g` -> `g being painted`) unless the verb is intransitive or the
    name said "is" (`waiting o1` -> `o1 waiting`, `is-moving a` -> `a moving`); with more the
    first argument acts (`lifting h c` -> `h lifting c`, `pointing s d` -> `s pointing at d`);
  - a verb: one in "-s" reads as its gerund (`supports` -> `{0} supporting {1}`, `knows` 1 ->
    `{0} being known`); `carry`, `hold` .. name the thing carried first (`carry ball1 left` ->
    `ball1 being carried by left`), the other VERBS the actor (`contain` -> `{0} containing
    {1}`);
  - a participle: `{0} being calibrated for {1}` (its preposition from PARTICIPLE_PREPOSITIONS,
    else "by"); a participle then nouns names a property (`communicated_soil_data` -> `the
    soil data of {0} being communicated`);
  - prepositions: `at p1` -> `the robot being at p1` (one argument: whoever acts is there);
    `{0} being on {1}`; "at X": `{0} being at {1}` (`at_lander ?x ?y`: X names the first
    argument's type) or, with one argument, X is there (`at-robby rooma` -> `robby being at
    rooma`, `lift-at f1` -> `the lift being at f1`); "X of": `{0} being the door of {1}`;
  - nouns: one argument is of that kind (`{0} being a package`); two are a relation (`the
    origin of p1 being f1`, `the destination of p1 being f3`; `next` as `d2 following d1`);
    a noun then a state with one argument is its property (`gripper-empty` -> `the gripper
    of {0} being empty`, `power_on` -> `the power of {0} being on`);
  - otherwise `{0} being ..` (`a being clear`, `coke not being served`).
  Arguments past those a rule places follow "with" (`{0} being blocked by {1} with {2} and
  {3}`), or "and" after a relation's value (`the base position of r being x1 and y1`).

Whether a word is a noun is guessed: not a preposition, not a participle or common adjective
(`-ed`, `-en`, `-able`, `-ible`, `-ful`, `-less`, `-ous`, `-ive`, and a short list such as
clear, free, empty, full). Verb forms come from hand morphology and the small IRREGULAR table:
the names of planning domains use few verbs, and a table is exact where a library (lemminflect
needs numpy and a second of start-up) would only guess the same. The guesses are only
defaults: `aspexplain lexicon` writes them out for a person to correct.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from functools import lru_cache

PREPOSITIONS = frozenset((
    "at", "on", "in", "into", "onto", "under", "above", "below", "over", "near", "inside",
    "outside", "behind", "beside", "between", "from", "to", "of", "with", "by", "off", "up",
    "down", "for", "through", "across", "along", "against", "within", "without", "around",
    "before", "after", "beyond", "toward", "towards", "upon"))
ADJECTIVES = frozenset((
    "clear", "free", "empty", "full", "open", "busy", "ready", "idle", "safe", "dirty", "clean",
    "dry", "wet", "hot", "cold", "alive", "dead", "visible", "available", "adjacent", "alone",
    "heavy", "light", "low", "high", "new", "old", "same", "different", "left", "right",
    "remaining", "never", "nonstop", "airborne"))
# nouns that end as adjectives do (`table` in "-able", `garden` in "-en")
_NOUNS = frozenset(("table", "cable", "fable", "timetable", "vegetable", "garden", "kitchen",
                    "oven", "token", "screen", "chicken", "citizen", "specimen", "children",
                    "women", "men", "hive", "olive", "bed", "shed", "sled"))
_ADJECTIVE_ENDINGS = ("ed", "en", "able", "ible", "ful", "less", "ous", "ive")
_VOWELS = "aeiou"
# IPC's glued names and compound verbs, split as they read; a table, as a segmenter may split
# them otherwise (`takeoff` is one word to wordninja, `ontable` too short to ask it)
GLUED = {
    "handempty": ("hand", "empty"), "ontable": ("on", "table"), "infridge": ("in", "fridge"),
    "takeoff": ("take", "off"), "pushback": ("push", "back"), "startup": ("start", "up"),
    "setup": ("set", "up"), "workat": ("work", "at"), "passby": ("pass", "by"),
    "leftof": ("left", "of"), "rightof": ("right", "of"), "zerox": ("zero", "x"),
    "zeroy": ("zero", "y"), "timedelta": ("time", "delta"), "hostname": ("host", "name"),
    "username": ("user", "name"), "pickup": ("pick", "up"), "putdown": ("put", "down"),
}
# long words that are one word though they might look glued (they start as a preposition
# does, or end as no suffix rule knows): never segmented
KNOWN = frozenset((
    "instrument", "includes", "attendant", "airborne", "nonstop", "microseconds", "distributor",
    "satellite", "direction", "calibration", "communicate", "equipped", "locatable",
    "available", "immersion", "temperature", "orientation", "condition", "passenger",
    "obstacle", "airplanetype", "destination", "executable", "operation", "scheduled", "delivered",
    "connected", "protected", "collected", "completed"))
# a long part ending so is taken as one English word without asking the segmenter
_WORD_ENDINGS = ("tion", "sion", "ment", "ness", "ity", "able", "ible", "ated", "ized", "ised",
                 "ing", "ance", "ence", "ator", "ous", "ive", "ship", "less", "ful", "ally",
                 "ure", "ery", "ory", "ist", "ism", "ate", "ected", "ured", "uted",
                 "ained", "ented", "ired", "ored", "ers", "ors", "ions")
_SEGMENT_FROM = 9  # letters: shorter parts are taken as one word
ABBREVIATIONS = {
    "obj": "object", "destin": "destination", "avail": "available", "pos": "position",
    "loc": "location", "succ": "successor", "num": "number", "dir": "direction",
    "temp": "temperature", "cond": "condition", "cred": "credential", "creds": "credentials",
    "curpos": "current position", "nextpos": "next position", "mem": "member"}
# verbs whose fact reads best as the verb with its arguments; the first four, as IPC uses
# them, name the thing carried first (gripper's `carry ?obj ?gripper`)
VERBS = frozenset(("carry", "hold", "contain", "support", "need", "own", "reach", "touch",
                   "cover", "connect", "use", "wear", "grip", "grasp", "include", "know"))
_PASSIVE_VERBS = frozenset(("carry", "hold", "grip", "grasp"))
# verbs that take no object: their one argument is who acts (`waiting o1` -> `o1 waiting`)
INTRANSITIVE = frozenset(("wait", "move", "go", "run", "work", "stand", "sit", "sleep", "fly",
                          "travel", "rest", "walk", "fall", "stay", "idle", "arrive", "live"))
# past participles that are not "-ed", by their base form (and the few gerunds' stems)
IRREGULAR = {
    "hold": "held", "make": "made", "do": "done", "know": "known", "build": "built",
    "put": "put", "get": "got", "take": "taken", "see": "seen", "give": "given",
    "find": "found", "keep": "kept", "leave": "left", "bring": "brought", "buy": "bought",
    "send": "sent", "set": "set", "cut": "cut", "lay": "laid", "pay": "paid", "say": "said",
    "sell": "sold", "tell": "told", "feed": "fed", "lead": "led", "read": "read",
    "drive": "driven", "ride": "ridden", "write": "written", "eat": "eaten", "fly": "flown",
    "draw": "drawn", "throw": "thrown", "show": "shown", "grow": "grown", "break": "broken",
    "choose": "chosen", "wear": "worn", "begin": "begun", "run": "run", "win": "won",
    "sit": "sat", "stand": "stood", "lose": "lost", "meet": "met", "hang": "hung",
    "stick": "stuck", "dig": "dug", "shoot": "shot", "hide": "hidden", "shake": "shaken",
    "freeze": "frozen", "go": "gone", "come": "come", "become": "become", "spin": "spun"}
# a participle that is also something else is not taken as one (`left of`, `set`, `read`)
_PARTICIPLES = frozenset(IRREGULAR.values()) - {"read", "set", "put", "cut", "run", "come",
                                                 "left", "led"}
# the preposition after a participle before its second argument; "by" (the agent) otherwise
PARTICIPLE_PREPOSITIONS = {
    "connected": "to", "calibrated": "for", "parked": "at", "painted": "in", "attached": "to",
    "linked": "to", "assigned": "to", "located": "at", "stored": "in", "loaded": "in",
    "visited": "by", "equipped": "with", "filled": "with", "configured": "for"}
# and after a gerund, or an adjective, with two arguments
VERB_PREPOSITIONS = {"pointing": "at", "looking": "at", "heading": "to", "waiting": "for",
                     "going": "to", "moving": "to"}
ADJECTIVE_PREPOSITIONS = {"visible": "from", "adjacent": "to", "available": "to",
                          "next": "to", "close": "to", "near": "to", "airborne": "at"}
# nouns whose value follows them directly (`having type t1`), not after "of"
VALUE_NOUNS = frozenset(("type", "bit", "paint", "colour", "color", "width", "size", "height",
                         "shape", "name", "value", "mode", "level", "kind"))
# nouns that take no article after a preposition (`on board s1`, `part of g1`)
NO_ARTICLE = frozenset(("board", "part", "top", "time", "foot"))
# names a domain writes without "the"
PROPER = frozenset(("robby",))
# nouns that lead action names in IPC domains, which would read as made-up verbs ("basing
# left", "credsing"): such an action is a move when a direction follows and is done otherwise
NOT_VERBS = frozenset(("base", "gripper", "arm", "hand", "camera", "lift", "elevator", "truck",
                       "robot", "net", "smb", "wmic", "creds"))
_COMMANDS = frozenset(("net", "smb", "wmic", "creds"))  # caldera's: Windows commands
_DIRECTIONS = frozenset(("left", "right", "up", "down", "above", "below", "forward",
                         "backward", "back", "north", "south", "east", "west"))
ADVERBS = {"close": "closely", "quick": "quickly", "slow": "slowly", "careful": "carefully"}
# the verbs such an adverb leads (`ClosePassby`); `close-door` is closing, not "closely"
_ADVERB_VERBS = frozenset(("pass", "approach", "follow", "drive", "move", "turn", "walk"))
_STATE_ADVERBS = frozenset(("on", "off"))  # `power_on`: a state, not a place
_TIME_WORDS = frozenset(("today", "tomorrow", "yesterday", "now"))
_NEGATIONS = frozenset(("not", "no", "non"))
_BASE_FORMS = {"has": "have", "does": "do", "goes": "go", "is": "be"}
_MOTION_VERBS = frozenset(("traverse", "move", "go", "drive", "fly", "navigate", "travel",
                           "walk", "sail", "pushback"))

_segmenter: Callable[[str], list[str]] | None = None


def _segment(part: str) -> list[str]:
    """A glued lower-case name the tables do not know, split into words (`objscheduled` ->
    `obj scheduled`). Hand rules cannot do this: where the words meet is only known with a
    list of English words and their frequencies. wordninja is that list and a small dynamic
    program: pure Python, no dependencies, and it keeps real words whole (`instrument`,
    `includes`), where splitting at a glued preposition gave "in strument". Building its
    table costs about 0.7 s, so it is imported here, at the first name that needs it, never at
    start-up (a run with a lexicon, or of names the tables know, never loads it); without it
    installed a name stays whole."""
    global _segmenter
    if _segmenter is None:
        try:
            import wordninja
        except ImportError:  # pragma: no cover - a declared dependency
            _segmenter = lambda text: [text]  # noqa: E731
        else:
            _segmenter = wordninja.split
    pieces = [piece.lower() for piece in _segmenter(part)]
    if len(pieces) < 2 or any(len(piece) < 2 for piece in pieces):  # `wmic` -> `wmi c`: noise
        return [part]
    return pieces


def _looks_like_one_word(part: str) -> bool:
    stem = part[:-1] if part.endswith("s") else part
    return (len(part) < _SEGMENT_FROM or part in KNOWN or stem in KNOWN
            or part.endswith(_WORD_ENDINGS) or stem.endswith(_WORD_ENDINGS))


def _split(part: str) -> list[str]:
    if part in GLUED:
        return list(GLUED[part])
    if not (part.isalpha() and part.islower()) or _looks_like_one_word(part):
        return [part]
    return _segment(part)


def words(name: str) -> list[str]:
    """`inFridge` -> [in, fridge], `pick-up` -> [pick, up], `AT_ROBOT` -> [at, robot]."""
    if name.isupper():
        name = name.lower()
    spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])|[-_]+", " ", name)
    result = []
    for part in spaced.split():
        if not (part.isupper() and len(part) > 1):
            part = part.lower()
        result += _split(part)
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


def _short_syllable(verb: str) -> bool:
    """get, stop, drop, put: one vowel between consonants, so the last doubles (`getting`)."""
    vowel_groups = re.findall(f"[{_VOWELS}]+", verb)
    return (len(verb) >= 3 and len(vowel_groups) == 1 and verb[-1] not in _VOWELS + "wxy"
            and verb[-2] in _VOWELS and verb[-3] not in _VOWELS)


def gerund(verb: str) -> str:
    """serve -> serving, get -> getting, stack -> stacking, tie -> tying, see -> seeing."""
    if is_gerund(verb) or not verb.isalpha() or not verb.islower():
        return verb
    if verb.endswith("ie"):
        return verb[:-2] + "ying"
    if verb.endswith("e") and not verb.endswith(("ee", "oe", "ye")) and len(verb) > 2:
        return verb[:-1] + "ing"
    if _short_syllable(verb):
        return verb + verb[-1] + "ing"
    return verb + "ing"


def _base_of_gerund(word: str) -> str:
    """holding -> hold, moving -> move, stopping -> stop, tying -> tie (for the tables)."""
    stem = word[:-3]
    if stem.endswith("y") and len(stem) == 2:
        return stem[0] + "ie"
    if len(stem) > 2 and stem[-1] == stem[-2] and stem[-1] not in _VOWELS + "lsz":
        return stem[:-1]
    if stem + "e" in IRREGULAR or stem + "e" in INTRANSITIVE or stem + "e" in VERBS:
        return stem + "e"
    return stem


def participle(verb: str) -> str:
    """hold -> held, carry -> carried, stop -> stopped, paint -> painted, holding -> held."""
    if is_gerund(verb):
        stem = verb[:-3]
        base = _base_of_gerund(verb)
        if base in IRREGULAR:
            return IRREGULAR[base]
        if base.endswith("ie"):
            return base + "d"
        if stem.endswith("y") and stem[-2:-1] not in tuple(_VOWELS):
            return stem[:-1] + "ied"
        return stem + "ed"  # moving -> moved, stopping -> stopped, painting -> painted
    if verb in IRREGULAR:
        return IRREGULAR[verb]
    if verb.endswith("e"):
        return verb + "d"
    if verb.endswith("y") and verb[-2:-1] not in tuple(_VOWELS):
        return verb[:-1] + "ied"
    if _short_syllable(verb):
        return verb + verb[-1] + "ed"
    return verb + "ed"


def _third_person_base(word: str) -> str:
    """supports -> support, includes -> include, watches -> watch, has -> have."""
    if word in _BASE_FORMS:
        return _BASE_FORMS[word]
    if word.endswith(("ches", "shes", "sses", "xes", "zes")):
        return word[:-2]
    return word[:-1]


def _is_participle(word: str) -> bool:
    return word.isalpha() and word not in _NOUNS and (
        (word.endswith("ed") and len(word) > 3) or word in _PARTICIPLES)


def _is_adjective(word: str) -> bool:
    return word in ADJECTIVES or (word.isalpha() and word.endswith(_ADJECTIVE_ENDINGS[2:])
                                  and word not in _NOUNS)


def _is_noun(word: str) -> bool:
    if word in _NOUNS:
        return True
    return (word.isalpha() and word not in PREPOSITIONS and word not in ADJECTIVES
            and word not in _NEGATIONS and word not in ("all", "some", "any")
            and not word.endswith(_ADJECTIVE_ENDINGS) and not is_gerund(word)
            and word not in _PARTICIPLES)


def _is_state(word: str) -> bool:
    """What something can be: clear, empty, scheduled, done, on."""
    return _is_adjective(word) or _is_participle(word) or word in _STATE_ADVERBS


def _article(word: str) -> str:
    return "an" if word[0] in _VOWELS else "a"


def _a(parts: list[str]) -> str:
    """A noun phrase with "a"/"an": `a package`, `an image`; a plural has none."""
    text = _escape(" ".join(parts))
    last = parts[-1]
    if (last.endswith("s") and not last.endswith(("ss", "us", "is"))) or not last.isalpha():
        return text
    return f"{_article(parts[0])} {text}"


def _the(parts: list[str]) -> str:
    """A noun phrase with "the", unless it names itself (`robby`) or takes none (`board`)."""
    text = _escape(" ".join(parts))
    if parts[0] in PROPER or parts[-1] in NO_ARTICLE or not parts[0].isalpha():
        return text
    return f"the {text}"


def _extra(start: int, arity: int, joiner: str = "with") -> str:
    """Arguments past those a rule placed: ` with {2}`, ` with {2} and {3}`."""
    slots = _slots(start, arity)
    if not slots:
        return ""
    listed = slots[0] if len(slots) == 1 else f"{', '.join(slots[:-1])} and {slots[-1]}"
    return f" {joiner} {listed}"


def _not(positive: bool) -> str:
    return "" if positive else "not "


def _being(positive: bool) -> str:
    return "being" if positive else "not being"


def _nullary(parts: list[str], positive: bool) -> str:
    """A fact without arguments: `violation` -> `there being a violation`, `inLab` -> `the
    robot being in the lab`, `servedDrink` -> `the drink having been served`, `chairInOffice`
    -> `the chair being in the office`, `labOpen` -> `the lab being open`."""
    being = _being(positive)
    first, last = parts[0], parts[-1]
    if first in ("have", "has") and len(parts) > 1:
        return f"the robot {'having' if positive else 'not having'} {_a(parts[1:])}"
    if all(_is_noun(part) for part in parts):
        return f"there being {_a(parts) if positive else 'no ' + _escape(' '.join(parts))}"
    if first in PREPOSITIONS and len(parts) > 1:
        return f"the robot {being} {first} {_place(parts[1:])}"
    if is_gerund(first):
        return f"the robot {_not(positive)}{_escape(' '.join(parts))}"
    if _is_participle(first) and len(parts) > 1 and all(_is_noun(p) for p in parts[1:]):
        having = "having" if positive else "not having"
        return f"{_the(parts[1:])} {having} been {first}"
    inner = [i for i, part in enumerate(parts) if i and part in PREPOSITIONS]
    if inner and all(_is_noun(part) for part in parts[:inner[0]]):
        split = inner[0]
        if split == len(parts) - 1:  # `lightOn`, `aIn`: the preposition says where it is
            return f"{_the(parts[:split])} {being} {parts[split]}"
        return f"{_the(parts[:split])} {being} {parts[split]} {_place(parts[split + 1:])}"
    if len(parts) > 1 and _is_state(last) and all(_is_noun(part) for part in parts[:-1]):
        return f"{_the(parts[:-1])} {being} {last}"
    return f"it {being} {_escape(' '.join(parts))}"


def _place(parts: list[str]) -> str:
    """What follows a preposition: `the lab`, `board`, `the goal pose`; as written if it is
    not plain nouns."""
    if parts and all(_is_noun(part) for part in parts):
        return _the(parts)
    return _escape(" ".join(parts))


@lru_cache(maxsize=4096)  # a plan words the same few names thousands of times
def action_template(name: str, arity: int) -> str:
    """`drive-truck` with 3 parameters -> `driving truck {0} {1} {2}`."""
    parts = words(name)
    if len(parts) == 1 and parts[0] in PREPOSITIONS:
        parts = ["going", *parts]
    elif parts[0] in NOT_VERBS and len(parts) > 1 and parts[-1] in _DIRECTIONS:
        parts = ["moving", *parts]
    elif parts[0] in _COMMANDS:
        parts = ["doing", *parts]
    elif parts[0] in ADVERBS and len(parts) > 1 and parts[1] in _ADVERB_VERBS:
        parts = [gerund(parts[1]), *parts[2:], ADVERBS[parts[0]]]
    else:
        parts = [gerund(parts[0]), *parts[1:]]
    return " ".join([_escape(" ".join(parts)), *_slots(0, arity)])


def _fact_words(name: str) -> tuple[list[str], bool]:
    """The predicate's words as a phrase uses them, and whether it said "is"."""
    parts = words(name)
    said_is = False
    if parts[0] in ("is", "are") and len(parts) > 1:  # `is-depot` reads as `depot`
        parts, said_is = parts[1:], True
    return [ABBREVIATIONS.get(part, part) for part in parts], said_is


@lru_cache(maxsize=4096)
def predicate_template(name: str, arity: int, positive: bool = True) -> str:
    """A fact's default phrase: `served` 1 -> `{0} being served` (`{0} not being served`)."""
    parts, said_is = _fact_words(name)
    if parts[0] in _NEGATIONS and len(parts) > 1:
        return _negative_name(parts, arity, positive, said_is)
    return _fact(parts, arity, positive, said_is)


def _negative_name(parts: list[str], arity: int, positive: bool, said_is: bool) -> str:
    """`not-pushing`, `no-access`: the positive name's phrase, negated; a noun after "no" is
    had or not (`{0} having no access to {1}`, `{0} having access to {1}`)."""
    rest = parts[1:]
    if parts[0] == "no" and all(_is_noun(part) for part in rest):
        text = _escape(" ".join(rest))
        if arity == 0:
            return f"there being {'no ' + text if positive else _a(rest)}"
        return f"{{0}} having {'no ' if positive else ''}{text}{_extra(1, arity, 'to')}"
    return _fact(rest, arity, not positive, True)  # `not-pushing ?r`: r not pushing


def _fact(parts: list[str], arity: int, positive: bool, said_is: bool) -> str:
    if arity == 0:
        return _nullary(parts, positive)
    text = " ".join(parts)
    shown = _escape(text)
    being = _being(positive)
    first, last = parts[0], parts[-1]
    rest = parts[1:]
    if first == "prop" and rest and arity == 2:  # caldera's `prop_host ?a ?b`: a's host is b
        named = _escape(" ".join(rest))
        if not all(_is_noun(part) for part in rest):
            named += " property"  # `prop_elevated`: the elevated property of
        return f"the {named} of {{0}} {being} {{1}}"
    if first in ("have", "has") and rest:
        having = "having" if positive else "not having"
        if arity == 1:
            return f"{{0}} {having} {_a(rest)}"
        if rest[-1] in VALUE_NOUNS:  # `has-type ?a ?t`: the value follows the noun
            return f"{{0}} {having} {_escape(' '.join(rest))} {{1}}{_extra(2, arity)}"
        return f"{{0}} {having} {_a(rest)} of {{1}}{_extra(2, arity)}"
    if first == "can" and rest:
        verb = _escape(" ".join(rest))
        if rest[0] in _MOTION_VERBS and arity >= 3:
            return f"{{0}} {being} able to {verb} from {{1}} to {{2}}{_extra(3, arity)}"
        return f"{{0}} {being} able to {verb} {{1}}{_extra(2, arity)}"
    if is_gerund(first) and first not in ADJECTIVES:
        return _progressive(parts, arity, positive, said_is)
    if len(parts) == 1 and text in VERBS:
        return _verb(text, arity, positive)
    if (len(parts) <= 2 and first.endswith("s") and len(first) >= 3
            and not first.endswith(("ss", "us", "is"))
            and (_third_person_base(first) in VERBS
                 or (len(parts) == 1 and arity == 2 and _is_noun(first)))):
        base = _third_person_base(first)  # `supports`, `owns`, `knows_property`
        if arity == 1 and len(parts) == 1:
            return f"{{0}} {being} {participle(base)}"
        return (f"{{0}} {_not(positive)}{gerund(base)} {_escape(' '.join(rest))}".rstrip()
                + f" {{1}}{_extra(2, arity)}")
    if _is_participle(first):
        return _participle(parts, arity, positive)
    if arity == 1 and text in PREPOSITIONS:  # `at ?p`: whoever acts is at {0}
        return f"the robot {being} {text} {{0}}"
    if first == "at" and rest and arity <= 2:
        if arity == 1:
            return f"{_the(rest)} {being} at {{0}}"
        return f"{{0}} {being} at {{1}}"  # `at_lander ?x ?y`: the rest names {0}'s type
    if first in PREPOSITIONS:
        if arity == 1:
            return f"{{0}} {being} {first} {_place(rest) if rest else ''}".rstrip()
        return f"{{0}} {being} {shown} {{1}}{_extra(2, arity)}"
    if last in PREPOSITIONS and last not in _STATE_ADVERBS and len(parts) > 1:
        head = parts[:-1]
        if arity == 1:
            return f"{_the(head)} {being} {last} {{0}}"
        named = (_escape(" ".join(head)) if any(_is_adjective(p) for p in head)
                 else _the(head))
        return f"{{0}} {being} {named} {last} {{1}}{_extra(2, arity)}"
    if len(parts) == 1 and text in _TIME_WORDS:
        return f"{{0}} {being} {shown}{_extra(1, arity)}"
    if text == "next" and arity == 2:  # `next ?d1 ?d2`: d2 comes after d1
        return f"{{1}} {_not(positive)}following {{0}}"
    nouns = all(_is_noun(part) for part in parts)
    if nouns or (len(parts) > 1 and _is_adjective(first)
                 and all(_is_noun(p) for p in rest)):
        if arity == 1:
            return f"{{0}} {being} {_a(parts) if len(parts) == 1 else _the(parts)}"
        return f"the {shown} of {{0}} {being} {{1}}{_extra(2, arity, 'and')}"
    if (arity == 1 and len(parts) > 1 and (_is_adjective(last) or last in _STATE_ADVERBS)
            and all(_is_noun(p) for p in parts[:-1])):  # `gripper-empty ?r`, `power_on ?i`
        return f"the {_escape(' '.join(parts[:-1]))} of {{0}} {being} {last}"
    if len(parts) == 1 and _is_adjective(text) and arity >= 2:
        preposition = ADJECTIVE_PREPOSITIONS.get(text, "to")
        return f"{{0}} {being} {shown} {preposition} {{1}}{_extra(2, arity)}"
    return f"{{0}} {being} {shown}{_extra(1, arity)}"


def _progressive(parts: list[str], arity: int, positive: bool, said_is: bool) -> str:
    """An "-ing" word first: `holding b` -> `b being held`, `lifting h c` -> `h lifting c`,
    `going_up p1` -> `p1 going up`, `is-moving a` -> `a moving`."""
    verb, rest = parts[0], parts[1:]
    base = _base_of_gerund(verb)
    shown = _escape(" ".join(parts))
    if arity == 1:
        if rest or said_is or base in INTRANSITIVE:
            return f"{{0}} {_not(positive)}{shown}"
        return f"{{0}} {_being(positive)} {participle(verb)}"
    preposition = "" if rest else VERB_PREPOSITIONS.get(verb, "")
    linked = f" {preposition}" if preposition else ""
    return f"{{0}} {_not(positive)}{shown}{linked} {{1}}{_extra(2, arity)}"


def _verb(verb: str, arity: int, positive: bool) -> str:
    """`carry ?o ?g` -> `{0} being carried by {1}`, `contain ?a ?b` -> `{0} containing {1}`."""
    if arity == 1:
        return f"{{0}} {_being(positive)} {participle(verb)}"
    if verb in _PASSIVE_VERBS:
        return f"{{0}} {_being(positive)} {participle(verb)} by {{1}}{_extra(2, arity)}"
    return f"{{0}} {_not(positive)}{gerund(verb)} {{1}}{_extra(2, arity)}"


def _participle(parts: list[str], arity: int, positive: bool) -> str:
    """`calibrated ?c ?r` -> `{0} being calibrated for {1}`, `communicated_soil_data ?w` ->
    `the soil data of {0} being communicated`."""
    first, rest = parts[0], parts[1:]
    being = _being(positive)
    if rest and all(_is_noun(part) for part in rest):
        return (f"the {_escape(' '.join(rest))} of {{0}} {being} {first}"
                f"{_extra(1, arity)}")
    shown = _escape(" ".join(parts))
    if rest and rest[-1] in PREPOSITIONS and arity >= 2:  # `connected-to ?a ?b`
        return f"{{0}} {being} {shown} {{1}}{_extra(2, arity)}"
    if arity == 1 or rest:
        return f"{{0}} {being} {shown}{_extra(1, arity)}"
    preposition = PARTICIPLE_PREPOSITIONS.get(first, "by")
    return f"{{0}} {being} {shown} {preposition} {{1}}{_extra(2, arity)}"

"""Turn links into the step-by-step explanations of design.md section 5.

Per step, in plan order: first why it is required (the D-links it consumes), then what it makes
possible (the E-links it produces, and the E-links from Init it consumes). Links from Init of
one kind to one consumer share a sentence. A D-link from a step more than one step back says
"earlier". `causal_explanations` words the causal links the standard way, for comparison.

Links come in groups (one fact, one consumer, all its producers), and a group is one sentence:
"Toggling (steps 0-4) results in on, which requires toggling (step 5)." (with an en dash). So
the text grows with the groups, not with producers times consumers. A fact that several steps
produce for one consumer (overdetermination, the paper's Sect. IV-B.2) is said as a fact, in
every producer's paragraph: "Both serving coffee and serving water result in having served a
drink, which fulfills the goal."; three or more "A, B and C all result in ..". Where a
producer and the consumer would read the same, both carry their step numbers, and no sentence
is said twice in one paragraph.

That is `detail` "full". The default, "normal", merges further so that a robot can say it:
within a paragraph, one sentence per fact and set of producers names every consumer it serves
("Moving rooma roomb results in robby being at roomb, which enables dropping ball1 roomb left,
dropping ball2 roomb right and moving roomb rooma."); a fact that Init and steps both give one
consumer is one sentence ("Instrument0 not being calibrated, which holds initially and results
from switching on instrument0 satellite0 earlier, requires calibrating ..."); facts no step of
the plan can change (types, connections: `Task.static`) are left out, counted in one closing
sentence unless `static` asks for them; and a superfluous step says first that it is not
needed, its demanders left to the JSON. "brief" says each step in one sentence
(brief.py).
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Callable, Iterable, Sequence

from aspexplain.explanation import (
    GOAL,
    INIT,
    CausalLink,
    Consumer,
    Explanation,
    LinkGroup,
    Sentence,
    StepExplanation,
    StepSpan,
)
from aspexplain.task.model import Fact, Task
from aspexplain.words.lexicon import Lexicon

DASH = "\N{EN DASH}"  # between the ends of a range of steps, as typeset text has it
# a list in a sentence of the default detail (Words.bounded_list): what a robot can say
LIST_WORDS = 30
LIST_MOST = 5


def sentence(text: str) -> str:
    """The text as a sentence: its first letter upper case, a full stop at the end."""
    return text[:1].upper() + text[1:] + "."


def join_phrases(phrases: Sequence[str]) -> str:
    """"a", "a and b", "a, b and c"."""
    if len(phrases) <= 2:
        return " and ".join(phrases)
    return ", ".join(phrases[:-1]) + " and " + phrases[-1]


def step_ranges(steps: Iterable[int]) -> list[tuple[int, int]]:
    """Runs of consecutive step numbers: 0 1 2 5 7 8 -> (0, 2), (5, 5), (7, 8)."""
    runs: list[tuple[int, int]] = []
    for step in steps:
        if runs and step == runs[-1][1] + 1:
            runs[-1] = (runs[-1][0], step)
        else:
            runs.append((step, step))
    return runs


def steps_phrase(steps: Sequence[int]) -> str:
    """"step 4", "steps 0-1999", "steps 0-3, 5 and 7-9", each range with an en dash."""
    runs = [str(a) if a == b else f"{a}{DASH}{b}" for a, b in step_ranges(steps)]
    noun = "step" if len(steps) == 1 else "steps"
    return f"{noun} {join_phrases(runs)}"


class Words:
    """The lexicon's words for the facts and steps of one task (each worded once)."""

    def __init__(self, task: Task, lexicon: Lexicon, bounded: bool = False) -> None:
        self.task = task
        self.lexicon = lexicon
        self.bounded = bounded  # lists name what fits in LIST_WORDS words and count the rest
        self.facts = {str(Fact(a, p)): Fact(a, p) for a in task.atoms for p in (True, False)}
        self.steps: dict[int, str] = {}
        self.fact_words: dict[str, str] = {}
        self.args = [step.args for step in task.steps]

    def fact(self, fact: str) -> str:
        words = self.fact_words.get(fact)
        if words is None:  # a fact is worded once: a long plan names it thousands of times
            words = self.fact_words[fact] = self.lexicon.fact(self.facts[fact])
        return words

    def step(self, index: int) -> str:
        if index not in self.steps:
            self.steps[index] = self.lexicon.action(self.task.steps[index])
        return self.steps[index]

    def bounded_list(self, phrases: Sequence[str], noun: str) -> list[str]:
        """`phrases`, or when bounded and longer than LIST_WORDS words or LIST_MOST phrases,
        those that fit (at least one) and "N more <noun>s" for the others, so that a sentence
        stays short enough to say; the JSON keeps every link."""
        if not self.bounded or len(phrases) <= 1:
            return list(phrases)
        kept: list[str] = []
        length = 0
        for phrase in phrases:
            length += len(phrase.split())
            if kept and (length > LIST_WORDS or len(kept) == LIST_MOST):
                break
            kept.append(phrase)
        rest = len(phrases) - len(kept)
        return [*kept, counted(rest, f"more {noun}")] if rest else kept

    def consumer(self, consumer: Consumer) -> str:
        return "the goal" if consumer == GOAL else self.step(int(consumer))

    def referents(self, steps: Iterable[int], facts: Iterable[str],
                  consumer: Consumer) -> tuple[str, ...]:
        """The objects named by the producers, the facts and the consumer, each once."""
        found: dict[str, None] = {}
        for args in dict.fromkeys(map(self.args.__getitem__, steps)):  # repeated steps once
            found.update(dict.fromkeys(args))
        for fact in facts:
            found.update(dict.fromkeys(self.facts[fact].atom.args))
        if consumer != GOAL:
            found.update(dict.fromkeys(self.task.steps[int(consumer)].args))
        return tuple(found)


def _initially(words: Words, facts: Sequence[str], verb: str, consumer: str) -> str:
    """"A and B hold initially and require C": several Init links of one kind, one sentence."""
    if len(facts) == 1:
        return sentence(f"{facts[0]} holds initially and {verb}s {consumer}")
    listed = join_phrases(words.bounded_list(facts, "fact"))
    return sentence(f"{listed} hold initially and {verb} {consumer}")


def producers_subject(producers: Sequence[str], after: str = "") -> tuple[str, str]:
    """The subject and its verb "result(s)" for one or more producers of one fact.

    Overdetermination (the paper's (8)) is said as a fact: "Both A and B result in ..",
    "A, B and C all result in ..", and one repeated action "A (steps 0-9) results in ..".
    """
    if len(producers) == 1:
        return producers[0] + after, "results"
    if len(producers) == 2:
        return f"both {producers[0]} and {producers[1]}{after}", "result"
    return f"{join_phrases(producers)}{after} all", "result"


def _by_wording(words: Words, steps: Iterable[int]) -> dict[str, list[int]]:
    """Steps grouped by how they read, in the order they first come."""
    by_wording: dict[str, list[int]] = {}
    for step in steps:
        by_wording.setdefault(words.step(step), []).append(step)
    return by_wording


def _producers(words: Words, steps: Sequence[int], consumers: Sequence[Consumer]
               ) -> tuple[list[str], set[str]]:
    """The producers' phrases, and the wordings that producers and consumers share.

    Producers that read the same are named once, with their step numbers when there are
    several; when a producer reads like a consumer, both carry their step numbers.
    """
    by_wording = _by_wording(words, steps)
    shared = {words.step(int(c)) for c in consumers if c != GOAL} & set(by_wording)
    return words.bounded_list([f"{wording} ({steps_phrase(own)})" if shared or len(own) > 1
                               else wording for wording, own in by_wording.items()],
                              "step"), shared


def _consumers_phrase(words: Words, consumers: Sequence[Consumer], shared: set[str],
                      verb: str) -> str:
    """"enables A, B and C and fulfills the goal": the steps by their wording (numbered
    where two read alike or one reads like a producer), the goal last."""
    steps = [int(c) for c in consumers if c != GOAL]
    named = [f"{wording} ({steps_phrase(own)})" if wording in shared or len(own) > 1
             else wording for wording, own in _by_wording(words, steps).items()]
    parts = [f"{verb} {join_phrases(words.bounded_list(named, 'step'))}"] if named else []
    if GOAL in consumers:
        parts.append("fulfills the goal")
    return " and ".join(parts)


def _link_sentence(words: Words, kind: str, group: LinkGroup) -> Sentence:
    """One sentence for the links of one fact from its steps (in plan order) to a consumer.

    Producers that read the same are named once, with their step numbers when there are
    several; when a producer reads like the consumer, both carry their step numbers.
    """
    steps, fact, consumer = group.steps, group.fact, group.consumer
    target = words.consumer(consumer)
    producers, shared = _producers(words, steps, [consumer])
    same = bool(shared)
    earlier = kind == "D" and consumer != GOAL and int(consumer) - steps[-1] > 1
    subject, verb = producers_subject(producers, " earlier" if earlier else "")
    links = (LinkGroup(group.kind, fact, consumer, False, steps),)
    referents = words.referents(steps, [fact], consumer)
    if consumer == GOAL:
        text = sentence(f"{subject} {verb} in {words.fact(fact)}, which fulfills the goal")
        return Sentence(text, links, referents)
    if same:
        target = f"{target} (step {consumer})"
    which = "requires" if kind == "D" else "enables"
    text = sentence(f"{subject} {verb} in {words.fact(fact)}, which {which} {target}")
    return Sentence(text, links, referents)


def _served_sentence(words: Words, groups: Sequence[LinkGroup]) -> Sentence:
    """One sentence for E-groups of one fact and one set of producers, naming every consumer:
    "A results in e, which enables B, C and D and fulfills the goal."."""
    steps, fact = groups[0].steps, groups[0].fact
    consumers = [group.consumer for group in groups]
    producers, shared = _producers(words, steps, consumers)
    subject, verb = producers_subject(producers)
    which = _consumers_phrase(words, consumers, shared, "enables")
    text = sentence(f"{subject} {verb} in {words.fact(fact)}, which {which}")
    links = tuple(LinkGroup(g.kind, fact, g.consumer, False, steps) for g in groups)
    found: dict[str, None] = {}
    for group in groups:
        found.update(dict.fromkeys(words.referents(steps, [fact], group.consumer)))
    return Sentence(text, links, tuple(found))


def _init_and_steps_sentence(words: Words, group: LinkGroup) -> Sentence:
    """A D-group that Init and steps both give one consumer, as one sentence: "e, which holds
    initially and results from A earlier, requires B"."""
    steps, fact, consumer = group.steps, group.fact, group.consumer
    producers, shared = _producers(words, steps, [consumer])
    earlier = consumer != GOAL and int(consumer) - steps[-1] > 1
    target = words.consumer(consumer)
    if shared:
        target = f"{target} (step {consumer})"
    text = sentence(f"{words.fact(fact)}, which holds initially and results from "
                    f"{join_phrases(producers)}{' earlier' if earlier else ''}, requires "
                    f"{target}")
    return Sentence(text, (group,), words.referents(steps, [fact], consumer))


_NUMBERS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten",
            "eleven", "twelve")


def number(count: int) -> str:
    """"one", "three", "24": small numbers in words, as said aloud."""
    return _NUMBERS[count] if count < len(_NUMBERS) else str(count)


def counted(count: int, noun: str) -> str:
    """"one fact", "three facts", "24 facts"."""
    return f"{number(count)} {noun}" if count == 1 else f"{number(count)} {noun}s"


def _static_sentence(words: Words, groups: Sequence[LinkGroup], consumer: int) -> Sentence:
    """The closing sentence that counts the facts no step changes, left out of the text:
    "Three facts that no step changes also enable this step."."""
    parts = []
    for kind, verb in (("E", "enable"), ("D", "require")):
        count = len(dict.fromkeys(g.fact for g in groups if g.kind == kind))
        if count:
            parts.append((count, verb + "s" if count == 1 else verb))
    (first, first_verb), *rest = parts
    text = f"{counted(first, 'fact')} that no step changes also {first_verb} this step"
    if rest:
        text += f", and {number(rest[0][0])} {rest[0][1]} it"
    links = tuple(groups)
    return Sentence(sentence(text), links,
                    words.referents((), [g.fact for g in groups], consumer))


def _superfluous_sentence(words: Words, step: int, groups: Sequence[LinkGroup]) -> Sentence:
    """A superfluous step says so first; its D-links (what would otherwise read as demanding
    it) are this sentence's links, not said: the JSON keeps them."""
    text = sentence(f"{words.step(step)} is not needed: the plan reaches the goal without it")
    return Sentence(text, tuple(groups), words.referents((), (), step))


def _consumer_order(consumer: Consumer) -> tuple[int, int]:
    return (1, 0) if consumer == GOAL else (0, int(consumer))


class GroupIndex:
    """Groups by consumer, and the E-groups each step is a producer in, found by bisection.

    For one fact, the groups sorted by consumer have windows that only move forward, so the
    groups holding producer j are one run of that list: those whose first step is at most j
    and whose last step is at least j.
    """

    def __init__(self, groups: Sequence[LinkGroup]) -> None:
        self.by_consumer: dict[Consumer, list[LinkGroup]] = {}
        by_fact: dict[str, list[LinkGroup]] = {}
        for group in groups:
            self.by_consumer.setdefault(group.consumer, []).append(group)
            if group.kind == "E" and group.steps:
                by_fact.setdefault(group.fact, []).append(group)
        self.e_by_fact: dict[str, tuple[list[LinkGroup], list[int], list[int]]] = {}
        for fact, fact_groups in by_fact.items():
            fact_groups.sort(key=lambda g: _consumer_order(g.consumer))
            self.e_by_fact[fact] = (fact_groups, [g.steps[0] for g in fact_groups],
                                    [g.steps[-1] for g in fact_groups])

    def consumed(self, consumer: Consumer) -> list[LinkGroup]:
        return self.by_consumer.get(consumer, [])

    def e_produced(self, step: int, facts: Iterable[str]) -> list[LinkGroup]:
        """The E-groups in which `step`, which makes `facts` true, is a producer."""
        found = []
        for fact in facts:
            if fact not in self.e_by_fact:
                continue
            groups, firsts, lasts = self.e_by_fact[fact]
            found += groups[bisect_left(lasts, step):bisect_right(firsts, step)]
        return sorted(found, key=lambda g: (_consumer_order(g.consumer), g.fact))


def _init_sentence(words: Words, index: GroupIndex, kind: str, consumer: Consumer,
                   keep: Callable[[LinkGroup], bool] = lambda group: True) -> list[Sentence]:
    """The links from Init of one kind to `consumer` (those `keep` keeps) as one sentence."""
    groups = [group for group in index.consumed(consumer)
              if group.kind == kind and group.init and keep(group)]
    if not groups:
        return []
    facts = [words.fact(group.fact) for group in groups]
    if consumer == GOAL:
        text = _initially(words, facts, "fulfill", "the goal")
    else:
        text = _initially(words, facts, "require" if kind == "D" else "enable",
                          words.consumer(consumer))
    links = tuple(LinkGroup(g.kind, g.fact, g.consumer, True, ()) for g in groups)
    return [Sentence(text, links, words.referents((), [g.fact for g in groups], consumer))]


def _said_once(sentences: Iterable[Sentence]) -> list[Sentence]:
    """Each text once, with the links and referents of every sentence that read so."""
    merged: dict[str, Sentence] = {}
    for said in sentences:
        first = merged.get(said.text)
        if first is None:
            merged[said.text] = said
        elif said is not first:
            merged[said.text] = Sentence(
                first.text, first.links + said.links,
                tuple(dict.fromkeys(first.referents + said.referents)))
    return list(merged.values())


NOTHING = "Nothing in the plan's links explains this step."
# An empty paragraph when a time limit cut the search short: links of undecided questions are
# left out, and one of them might have explained the step.
NOTHING_DECIDED = "Nothing decided within the time limit explains this step."
UNDECIDED = "Not decided within the time limit: "
# Undecided facts named in a step's paragraph; the rest are counted (all are in the list of
# what is undecided after the explanations).
NAMED_UNDECIDED = 3


def paragraph(step: int, action: str, sentences: Iterable[Sentence],
              nothing: str = NOTHING) -> StepExplanation:
    """A step's explanation from its sentences, each said once; `nothing` if there are none."""
    kept = tuple(_said_once(sentences))
    text = " ".join(s.text for s in kept) or nothing
    return StepExplanation(step, action, text, kept)


def _paragraphs(task: Task, sentences_of: Callable[[int], list[Sentence]],
                closing: list[Sentence], nothing: str = NOTHING) -> list[StepExplanation]:
    result = [paragraph(step.index, str(step), sentences_of(step.index), nothing)
              for step in task.steps]
    if closing:
        result.append(paragraph(len(task.steps), "goal", closing))
    return result


def undecided_sentences(explanation: Explanation, words: Words) -> dict[int, Sentence]:
    """For each step with questions a time limit left open, a sentence that says so.

    Without it, a step whose demanders were not decided would read as if nothing required it,
    or say that nothing in the plan's links explains it. A step none of whose facts was
    examined says that as one sentence; otherwise up to NAMED_UNDECIDED facts are named.
    """
    open_facts: dict[int, list[str]] = {}
    for demander in explanation.undecided:
        open_facts.setdefault(demander.step, []).append(demander.fact)
    said: dict[int, Sentence] = {}
    for step in explanation.unexamined_steps:
        text = f"{UNDECIDED}which facts require this step."
        said[step] = Sentence(text, (), words.referents((), (), step))
    for step, facts in open_facts.items():
        if step in said:
            continue
        shown = facts[:NAMED_UNDECIDED]
        named = [words.fact(fact) if fact in words.facts else fact for fact in shown]
        rest = len(facts) - len(named)
        if rest:
            named.append(f"{rest} other fact{'s' if rest > 1 else ''}")
        subject = named[0] if len(named) == 1 else f"each of {join_phrases(named)}"
        known = [fact for fact in shown if fact in words.facts]
        said[step] = Sentence(f"{UNDECIDED}whether {subject} requires this step.", (),
                              words.referents((), known, step))
    return said


ORDERS = ("d-first", "e-first")
DETAILS = ("brief", "normal", "full")


def _producers_key(group: LinkGroup) -> tuple[object, ...]:
    """Which set of producers a group has: a StepSpan is a slice of its fact's achievers,
    so its ends say which (without a tuple of thousands of steps for each paragraph)."""
    steps = group.steps
    if isinstance(steps, StepSpan):
        return (group.fact, group.init, steps[0], steps[-1], len(steps)) if steps else (
            group.fact, group.init)
    return (group.fact, group.init, tuple(steps))


def explanations(explanation: Explanation, task: Task, lexicon: Lexicon,
                 order: str = "d-first", detail: str = "normal",
                 static: bool = False) -> list[StepExplanation]:
    """One explanation per step (and one for the goal when Init alone fulfills part of it).

    `order` "d-first" says why a step is required before what it makes possible, as the
    paper's demonstrator did; "e-first" the other way round (the paper's Sect. VII). When a
    time limit cut the search short, a step with undecided questions ends with a sentence
    "Not decided within the time limit: ..." (a sentence without links). `detail` is
    "normal" (merged, the default) or "full" (one sentence per fact and consumer, every
    fact); "brief" is brief.py's. `static` keeps the facts no step changes.
    """
    merged = detail != "full"  # "full": one sentence per fact and consumer, every fact
    static = static or not merged
    words = Words(task, lexicon, bounded=merged)
    index = GroupIndex(explanation.link_groups)
    superfluous = set(explanation.superfluous_steps) if merged else set()
    shown: Callable[[LinkGroup], bool] = ((lambda group: True) if static
                                          else (lambda group: not group.static))
    serving: dict[tuple[object, ...], Sentence] = {}  # said alike by each producer

    def enabled_by(step: int) -> list[Sentence]:
        made = [str(fact) for fact in task.made(step)]
        by_producers: dict[tuple[object, ...], list[LinkGroup]] = {}
        for group in index.e_produced(step, made):
            # merged: one sentence per fact and producers; else one per consumer too
            key = _producers_key(group) if merged else (id(group),)
            by_producers.setdefault(key, []).append(group)
        for key, groups in by_producers.items():
            if key not in serving:
                serving[key] = (_served_sentence(words, groups) if merged
                                else _link_sentence(words, "E", groups[0]))
        return [serving[key] for key in by_producers]

    def sentences_of(step: int) -> list[Sentence]:
        consumed = index.consumed(step)
        d_groups = [g for g in consumed if g.kind == "D"]
        if step in superfluous:
            required = [_superfluous_sentence(words, step, d_groups)]
        else:
            required = _init_sentence(words, index, "D", step,
                                      lambda g: shown(g) and not (merged and g.steps))
            demanded = sorted((g for g in d_groups if g.steps),
                              key=lambda g: (g.steps[0], g.fact))
            required += [_init_and_steps_sentence(words, g) if merged and g.init
                         else _link_sentence(words, "D", g) for g in demanded]
        enabled = enabled_by(step) + _init_sentence(words, index, "E", step, shown)
        said = required + enabled if order == "d-first" else enabled + required
        hidden = [g for g in consumed if not shown(g)
                  and (g.kind == "E" or step not in superfluous)]
        if hidden:
            said.append(_static_sentence(words, hidden, step))
        return [*said, undecided[step]] if step in undecided else said

    undecided = undecided_sentences(explanation, words)
    # only open demander questions can leave links out; an open superfluous step cannot
    cut = bool(explanation.undecided or explanation.unexamined_steps)
    nothing = NOTHING_DECIDED if cut else NOTHING
    # the goal facts that Init alone gives are said, static or not: they are the goal
    return _paragraphs(task, sentences_of, _init_sentence(words, index, "E", GOAL), nothing)


def causal_explanations(explanation: Explanation, task: Task,
                        lexicon: Lexicon) -> list[StepExplanation]:
    """The standard approach: every causal link read as intended (the paper's (1) and (2))."""
    words = Words(task, lexicon)
    as_groups = [LinkGroup("E", c.fact, c.consumer, c.producer == INIT,
                           () if c.producer == INIT else (int(c.producer),))
                 for c in explanation.causal_links]
    index = GroupIndex(as_groups)

    def intended(step: int, group: LinkGroup) -> Sentence:
        target = ("fulfills the goal" if group.consumer == GOAL
                  else f"enables {words.consumer(group.consumer)}")
        text = sentence(f"the robot executes {words.step(step)} in order to "
                         f"achieve {words.fact(group.fact)}, which {target}")
        return Sentence(text, (CausalLink(step, group.fact, group.consumer),),
                        words.referents([step], [group.fact], group.consumer))

    def as_causal(sentences: list[Sentence]) -> list[Sentence]:
        return [Sentence(s.text, tuple(CausalLink(INIT, link.fact, link.consumer)
                                       for link in s.links), s.referents) for s in sentences]

    def sentences_of(step: int) -> list[Sentence]:
        made = [str(fact) for fact in task.made(step)]
        produced = [intended(step, group) for group in index.e_produced(step, made)]
        return produced + as_causal(_init_sentence(words, index, "E", step))

    return _paragraphs(task, sentences_of, as_causal(_init_sentence(words, index, "E", GOAL)))


def focus_on(entries: Iterable[StepExplanation], name: str) -> tuple[StepExplanation, ...]:
    """The sentences whose facts or steps mention object `name`; a paragraph left with none
    is dropped."""
    kept = []
    for entry in entries:
        sentences = [sentence for sentence in entry.sentences if sentence.mentions(name)]
        if sentences:
            kept.append(paragraph(entry.step, entry.action, sentences)._replace(
                when=entry.when))
    return tuple(kept)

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
)
from aspexplain.task.model import Fact, Task
from aspexplain.words.lexicon import Lexicon

DASH = "\N{EN DASH}"  # between the ends of a range of steps, as typeset text has it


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

    def __init__(self, task: Task, lexicon: Lexicon) -> None:
        self.task = task
        self.lexicon = lexicon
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


def _initially(facts: Sequence[str], verb: str, consumer: str) -> str:
    """"A and B hold initially and require C": several Init links of one kind, one sentence."""
    if len(facts) == 1:
        return sentence(f"{facts[0]} holds initially and {verb}s {consumer}")
    return sentence(f"{join_phrases(facts)} hold initially and {verb} {consumer}")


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


def _link_sentence(words: Words, kind: str, group: LinkGroup) -> Sentence:
    """One sentence for the links of one fact from its steps (in plan order) to a consumer.

    Producers that read the same are named once, with their step numbers when there are
    several; when a producer reads like the consumer, both carry their step numbers.
    """
    steps, fact, consumer = group.steps, group.fact, group.consumer
    by_wording: dict[str, list[int]] = {}
    for step in steps:
        by_wording.setdefault(words.step(step), []).append(step)
    target = words.consumer(consumer)
    same = consumer != GOAL and target in by_wording
    producers = [f"{wording} ({steps_phrase(own)})" if same or len(own) > 1 else wording
                 for wording, own in by_wording.items()]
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


def _consumer_order(consumer: Consumer) -> tuple[int, int]:
    return (1, 0) if consumer == GOAL else (0, int(consumer))


class _Index:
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


def _init_sentence(words: Words, index: _Index, kind: str, consumer: Consumer) -> list[Sentence]:
    groups = [group for group in index.consumed(consumer) if group.kind == kind and group.init]
    if not groups:
        return []
    facts = [words.fact(group.fact) for group in groups]
    if consumer == GOAL:
        text = _initially(facts, "fulfill", "the goal")
    else:
        text = _initially(facts, "require" if kind == "D" else "enable",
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


def _undecided_sentences(explanation: Explanation, words: Words) -> dict[int, Sentence]:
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


def explanations(explanation: Explanation, task: Task, lexicon: Lexicon,
                 order: str = "d-first") -> list[StepExplanation]:
    """One explanation per step (and one for the goal when Init alone fulfills part of it).

    `order` "d-first" says why a step is required before what it makes possible, as the
    paper's demonstrator did; "e-first" the other way round (the paper's Sect. VII). When a
    time limit cut the search short, a step with undecided questions ends with a sentence
    "Not decided within the time limit: ..." (a sentence without links).
    """
    words = Words(task, lexicon)
    index = _Index(explanation.link_groups)
    enabling: dict[int, Sentence] = {}  # one sentence per E-group, said by each producer

    def enabled_by(group: LinkGroup) -> Sentence:
        if id(group) not in enabling:
            enabling[id(group)] = _link_sentence(words, "E", group)
        return enabling[id(group)]

    def sentences_of(step: int) -> list[Sentence]:
        required = _init_sentence(words, index, "D", step)
        demanded = sorted((g for g in index.consumed(step) if g.kind == "D" and g.steps),
                          key=lambda g: (g.steps[0], g.fact))
        required += [_link_sentence(words, "D", g) for g in demanded]
        made = [str(fact) for fact in task.made(step)]
        enabled = [enabled_by(group) for group in index.e_produced(step, made)]
        enabled += _init_sentence(words, index, "E", step)
        said = required + enabled if order == "d-first" else enabled + required
        return [*said, undecided[step]] if step in undecided else said

    undecided = _undecided_sentences(explanation, words)
    # only open demander questions can leave links out; an open superfluous step cannot
    cut = bool(explanation.undecided or explanation.unexamined_steps)
    nothing = NOTHING_DECIDED if cut else NOTHING
    return _paragraphs(task, sentences_of, _init_sentence(words, index, "E", GOAL), nothing)


def causal_explanations(explanation: Explanation, task: Task,
                        lexicon: Lexicon) -> list[StepExplanation]:
    """The standard approach: every causal link read as intended (the paper's (1) and (2))."""
    words = Words(task, lexicon)
    as_groups = [LinkGroup("E", c.fact, c.consumer, c.producer == INIT,
                           () if c.producer == INIT else (int(c.producer),))
                 for c in explanation.causal_links]
    index = _Index(as_groups)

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
            kept.append(paragraph(entry.step, entry.action, sentences))
    return tuple(kept)

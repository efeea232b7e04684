"""The explanations of a temporal plan (design-temporal.md 6): design.md's templates over
snaps, naming the snap where it matters.

A durative step produces a fact at its start or at its end: "The end of opening the door
results in the door being open, ..."; a consumer reads it at its start ("which enables moving
..."), throughout ("which must hold throughout moving ...") or at its end ("which enables the
end of moving ..."). Per step, as design.md section 5 has it: first why it is required (its
D-links, from Init and from the snaps before its start, "earlier" when the producer is more
than one step back), then what it makes possible (the E-links its snaps produce, and those
from Init that it consumes). A step's heading shows its times, `2 (close-door) 5.01-7.01`.
"""

from __future__ import annotations

from collections.abc import Sequence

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
from aspexplain.task.model import Task
from aspexplain.task.timeline import shown_time
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import (
    DASH,
    NOTHING,
    NOTHING_DECIDED,
    Words,
    join_phrases,
    paragraph,
    producers_subject,
    sentence,
)


def _producer(words: Words, step: int, snap: str | None) -> str:
    action = words.step(step)
    return action if snap is None else f"the {snap} of {action}"


def _reading(words: Words, kind: str, consumer: Consumer, snap: str | None) -> str:
    """"which requires X", "which enables X", "which must hold throughout X", ..."""
    if consumer == GOAL:
        return "which fulfills the goal"
    action = words.step(int(consumer))
    if kind == "D":
        return f"which requires {action}"
    if snap == "over all":
        return f"which must hold throughout {action}"
    if snap == "end":
        return f"which enables the end of {action}"
    return f"which enables {action}"


def _initially(words: Words, groups: Sequence[LinkGroup]) -> Sentence:
    """"A and B hold initially and enable X": the Init links of one kind to one snap."""
    first = groups[0]
    facts = [words.fact(g.fact) for g in groups]
    reading = _reading(words, first.kind, first.consumer, first.consumer_snap)
    verb = reading.removeprefix("which ")
    if len(facts) == 1:
        text = sentence(f"{facts[0]} holds initially and {verb}")
    else:
        verb = {"requires": "require", "enables": "enable", "fulfills": "fulfill",
                "must": "must"}[verb.split()[0]] + verb[len(verb.split()[0]):]
        text = sentence(f"{join_phrases(facts)} hold initially and {verb}")
    links = tuple(LinkGroup(g.kind, g.fact, g.consumer, True, (), g.consumer_snap)
                  for g in groups)
    return Sentence(text, links, words.referents((), [g.fact for g in groups], first.consumer))


def _link_sentence(words: Words, groups: Sequence[LinkGroup]) -> Sentence:
    """The links of one fact from the same producing snaps to one or more consumer snaps:
    "The end of A results in F, which must hold throughout B and enables C"."""
    group = groups[0]
    named = dict.fromkeys(_producer(words, step, snap)
                          for step, snap in zip(group.steps, group.producer_snaps, strict=True))
    producers = list(named)
    consumer = group.consumer
    earlier = (group.kind == "D" and consumer != GOAL
               and int(consumer) - group.steps[-1] > 1)
    subject, verb = producers_subject(producers, " earlier" if earlier else "")
    readings = [_reading(words, g.kind, g.consumer, g.consumer_snap).removeprefix("which ")
                for g in groups]
    text = sentence(f"{subject} {verb} in {words.fact(group.fact)}, "
                    f"which {join_phrases(list(dict.fromkeys(readings)))}")
    links = tuple(LinkGroup(g.kind, g.fact, g.consumer, False, tuple(g.steps),
                            g.consumer_snap, g.producer_snaps) for g in groups)
    referents: dict[str, None] = {}
    for g in groups:
        referents.update(dict.fromkeys(words.referents(g.steps, [g.fact], g.consumer)))
    return Sentence(text, links, tuple(referents))


def _when(task: Task, step: int) -> str:
    entry = task.steps[step]
    if entry.time is None:
        return ""
    if entry.end is None:
        return shown_time(entry.time)
    return f"{shown_time(entry.time)}{DASH}{shown_time(entry.finish or entry.time)}"


def _inits_by_snap(groups: Sequence[LinkGroup]) -> list[list[LinkGroup]]:
    by_snap: dict[str | None, list[LinkGroup]] = {}
    for group in groups:
        by_snap.setdefault(group.consumer_snap, []).append(group)
    order = {"start": 0, None: 0, "over all": 1, "end": 2}
    return [by_snap[snap] for snap in sorted(by_snap, key=lambda s: order[s])]


def temporal_explanations(explanation: Explanation, task: Task, lexicon: Lexicon,
                          order: str = "d-first") -> list[StepExplanation]:
    """One explanation per step of a temporal plan, D-links first (`order` "e-first": E-links
    first), and one for the goal when Init alone fulfills part of it."""
    words = Words(task, lexicon)
    consumed: dict[Consumer, list[LinkGroup]] = {}
    produced: dict[int, list[LinkGroup]] = {}
    for group in explanation.link_groups:
        consumed.setdefault(group.consumer, []).append(group)
        if group.kind == "E":
            for producer in dict.fromkeys(group.steps):
                produced.setdefault(producer, []).append(group)
    said: dict[tuple[int, ...], Sentence] = {}

    def once(*groups: LinkGroup) -> Sentence:
        key = tuple(id(g) for g in groups)
        if key not in said:
            said[key] = _link_sentence(words, groups)
        return said[key]

    def merged(groups: Sequence[LinkGroup]) -> list[Sentence]:
        """One sentence per fact and set of producing snaps, naming every consumer."""
        by_source: dict[tuple[str, tuple[int, ...], tuple[str | None, ...]],
                        list[LinkGroup]] = {}
        for g in groups:
            by_source.setdefault((g.fact, tuple(g.steps), g.producer_snaps), []).append(g)
        return [once(*same) for same in by_source.values()]

    cut = bool(explanation.undecided or explanation.unexamined_steps)
    result = []
    for step in task.steps:
        i = step.index
        mine = consumed.get(i, [])
        required = [_initially(words, groups) for groups in _inits_by_snap(
            [g for g in mine if g.kind == "D" and g.init])]
        required += [once(g) for g in sorted((g for g in mine if g.kind == "D" and g.steps),
                                             key=lambda g: (g.steps[0], g.fact))]
        enabled = merged(produced.get(i, []))
        enabled += [_initially(words, groups) for groups in _inits_by_snap(
            [g for g in mine if g.kind == "E" and g.init])]
        sentences = required + enabled if order == "d-first" else enabled + required
        entry = paragraph(i, str(step), sentences, NOTHING_DECIDED if cut else NOTHING)
        result.append(entry._replace(when=_when(task, i)))
    closing = [g for g in consumed.get(GOAL, []) if g.kind == "E" and g.init]
    if closing:
        result.append(paragraph(len(task.steps), "goal", [_initially(words, closing)]))
    return result


def temporal_causal_explanations(explanation: Explanation, task: Task,
                                 lexicon: Lexicon) -> list[StepExplanation]:
    """The causal links read as intended, between snaps."""
    words = Words(task, lexicon)
    by_producer: dict[int, list[CausalLink]] = {}
    inits: dict[Consumer, list[CausalLink]] = {}
    for link in explanation.causal_links:
        if link.producer == INIT:
            inits.setdefault(link.consumer, []).append(link)
        else:
            by_producer.setdefault(int(link.producer), []).append(link)
    result = []
    for step in task.steps:
        i = step.index
        sentences = []
        for link in by_producer.get(i, []):
            doer = _producer(words, i, link.producer_snap)
            target = _reading(words, "E", link.consumer, link.consumer_snap)
            sentences.append(Sentence(
                sentence(f"the robot executes {doer} in order to achieve "
                         f"{words.fact(link.fact)}, {target}"),
                (link,), words.referents([i], [link.fact], link.consumer)))
        mine = [LinkGroup("E", c.fact, c.consumer, True, (), c.consumer_snap)
                for c in inits.get(i, [])]
        for groups in _inits_by_snap(mine):
            said = _initially(words, groups)
            sentences.append(Sentence(said.text, tuple(
                CausalLink(INIT, g.fact, g.consumer, None, g.consumer_snap) for g in groups),
                said.referents))
        entry = paragraph(i, str(step), sentences)
        result.append(entry._replace(when=_when(task, i)))
    goal = [LinkGroup("E", c.fact, GOAL, True, ()) for c in inits.get(GOAL, [])]
    if goal:
        said = _initially(words, goal)
        result.append(paragraph(len(task.steps), "goal", [Sentence(
            said.text, tuple(CausalLink(INIT, g.fact, GOAL) for g in goal), said.referents)]))
    return result

"""Turn links into the step-by-step explanations of design.md section 5.

Per step, in plan order: first why it is required (the D-links it consumes), then what it makes
possible (the E-links it produces, and the E-links from Init it consumes). Links from Init of
one kind to one consumer share a sentence. A D-link from a step more than one step back says
"earlier". `causal_explanations` words the causal links the standard way, for comparison.

Links come in groups (one fact, one consumer, all its producers), and a group is one sentence:
"Toggle (steps 0-4) results in on, which requires toggle (step 5)." (with an en dash). So
the text grows with the groups, not with producers times consumers. Where a producer and the
consumer would read the same, both carry their step numbers, and no sentence is said twice
in one paragraph.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Callable, Iterable, Sequence

from aspexplain.explanation import (
    GOAL,
    INIT,
    Consumer,
    Explanation,
    LinkGroup,
    StepExplanation,
)
from aspexplain.lexicon import Lexicon
from aspexplain.task import Fact, Task

DASH = "\N{EN DASH}"  # between the ends of a range of steps, as typeset text has it


def _sentence(text: str) -> str:
    return text[:1].upper() + text[1:] + "."


def _join(phrases: Sequence[str]) -> str:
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
    return f"{noun} {_join(runs)}"


class _Words:
    def __init__(self, task: Task, lexicon: Lexicon) -> None:
        self.task = task
        self.lexicon = lexicon
        self.facts = {str(Fact(a, p)): Fact(a, p) for a in task.atoms for p in (True, False)}
        self.steps: dict[int, str] = {}

    def fact(self, fact: str) -> str:
        return self.lexicon.fact(self.facts[fact])

    def step(self, index: int) -> str:
        if index not in self.steps:
            self.steps[index] = self.lexicon.action(self.task.steps[index])
        return self.steps[index]

    def consumer(self, consumer: Consumer) -> str:
        return "the goal" if consumer == GOAL else self.step(int(consumer))


def _initially(facts: Sequence[str], verb: str, consumer: str) -> str:
    """"A and B hold initially and require C": several Init links of one kind, one sentence."""
    if len(facts) == 1:
        return _sentence(f"{facts[0]} holds initially and {verb}s {consumer}")
    return _sentence(f"{_join(facts)} hold initially and {verb} {consumer}")


def _link_sentence(words: _Words, kind: str, steps: Sequence[int], fact: str,
                   consumer: Consumer) -> str:
    """One sentence for the links of one fact from `steps` (in plan order) to `consumer`.

    Producers that read the same are named once, with their step numbers when there are
    several; when a producer reads like the consumer, both carry their step numbers.
    """
    by_wording: dict[str, list[int]] = {}
    for step in steps:
        by_wording.setdefault(words.step(step), []).append(step)
    target = words.consumer(consumer)
    same = consumer != GOAL and target in by_wording
    producers = [f"{wording} ({steps_phrase(own)})" if same or len(own) > 1 else wording
                 for wording, own in by_wording.items()]
    earlier = kind == "D" and consumer != GOAL and int(consumer) - steps[-1] > 1
    subject = _join(producers) + (" earlier" if earlier else "")
    verb = "results" if len(producers) == 1 else "result"
    if consumer == GOAL:
        return _sentence(f"{subject} {verb} in {words.fact(fact)}, which fulfills the goal")
    if same:
        target = f"{target} (step {consumer})"
    which = "requires" if kind == "D" else "enables"
    return _sentence(f"{subject} {verb} in {words.fact(fact)}, which {which} {target}")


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


def _init_sentence(words: _Words, index: _Index, kind: str, consumer: Consumer) -> list[str]:
    facts = [words.fact(group.fact) for group in index.consumed(consumer)
             if group.kind == kind and group.init]
    if not facts:
        return []
    if consumer == GOAL:
        return [_initially(facts, "fulfill", "the goal")]
    return [_initially(facts, "require" if kind == "D" else "enable", words.consumer(consumer))]


def _paragraphs(task: Task, sentences_of: Callable[[int], list[str]],
                closing: list[str]) -> list[StepExplanation]:
    result = []
    for step in task.steps:
        sentences = list(dict.fromkeys(sentences_of(step.index)))  # each said once
        text = " ".join(sentences) or "Nothing in the plan's links explains this step."
        result.append(StepExplanation(step.index, str(step), text))
    if closing:
        result.append(StepExplanation(len(task.steps), "goal", " ".join(closing)))
    return result


def explanations(explanation: Explanation, task: Task, lexicon: Lexicon) -> list[StepExplanation]:
    """One explanation per step (and one for the goal when Init alone fulfills part of it)."""
    words = _Words(task, lexicon)
    index = _Index(explanation.link_groups)

    def sentences_of(step: int) -> list[str]:
        required = _init_sentence(words, index, "D", step)
        demanded = sorted((g for g in index.consumed(step) if g.kind == "D" and g.steps),
                          key=lambda g: (g.steps[0], g.fact))
        required += [_link_sentence(words, "D", g.steps, g.fact, step) for g in demanded]
        made = [str(fact) for fact in task.made(step)]
        enabled = [_link_sentence(words, "E", [step], group.fact, group.consumer)
                   for group in index.e_produced(step, made)]
        enabled += _init_sentence(words, index, "E", step)
        return required + enabled

    return _paragraphs(task, sentences_of, _init_sentence(words, index, "E", GOAL))


def causal_explanations(explanation: Explanation, task: Task,
                        lexicon: Lexicon) -> list[StepExplanation]:
    """The standard approach: every causal link read as intended (the paper's (1) and (2))."""
    words = _Words(task, lexicon)
    as_groups = [LinkGroup("E", c.fact, c.consumer, c.producer == INIT,
                           () if c.producer == INIT else (int(c.producer),))
                 for c in explanation.causal_links]
    index = _Index(as_groups)

    def intended(step: int, group: LinkGroup) -> str:
        target = ("fulfills the goal" if group.consumer == GOAL
                  else f"enables {words.consumer(group.consumer)}")
        return _sentence(f"the robot executes {words.step(step)} in order to "
                         f"achieve {words.fact(group.fact)}, which {target}")

    def sentences_of(step: int) -> list[str]:
        made = [str(fact) for fact in task.made(step)]
        produced = [intended(step, group) for group in index.e_produced(step, made)]
        return produced + _init_sentence(words, index, "E", step)

    return _paragraphs(task, sentences_of, _init_sentence(words, index, "E", GOAL))

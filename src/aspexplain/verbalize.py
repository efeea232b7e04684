"""Turn links into the step-by-step explanations of design.md section 5.

Per step, in plan order: first why it is required (the D-links it consumes), then what it makes
possible (the E-links it produces, and the E-links from Init it consumes). Links from Init of
one kind to one consumer share a sentence. A D-link from a step more than one step back says
"earlier". `causal_explanations` words the causal links the standard way, for comparison.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from aspexplain.explanation import (
    GOAL,
    INIT,
    Consumer,
    Explanation,
    Link,
    StepExplanation,
)
from aspexplain.lexicon import Lexicon
from aspexplain.task import Fact, Task


def _sentence(text: str) -> str:
    return text[:1].upper() + text[1:] + "."


def _join(phrases: Sequence[str]) -> str:
    if len(phrases) <= 2:
        return " and ".join(phrases)
    return ", ".join(phrases[:-1]) + " and " + phrases[-1]


class _Words:
    def __init__(self, task: Task, lexicon: Lexicon) -> None:
        self.task = task
        self.lexicon = lexicon
        self.facts = {str(Fact(a, p)): Fact(a, p) for a in task.atoms for p in (True, False)}

    def fact(self, fact: str) -> str:
        return self.lexicon.fact(self.facts[fact])

    def step(self, index: int) -> str:
        return self.lexicon.action(self.task.steps[index])

    def consumer(self, consumer: Consumer) -> str:
        return "the goal" if consumer == GOAL else self.step(int(consumer))


def _initially(facts: Sequence[str], verb: str, consumer: str) -> str:
    """"A and B hold initially and require C": several Init links of one kind, one sentence."""
    if len(facts) == 1:
        return _sentence(f"{facts[0]} holds initially and {verb}s {consumer}")
    return _sentence(f"{_join(facts)} hold initially and {verb} {consumer}")


def _step_link(words: _Words, link: Link) -> str:
    producer = words.step(int(link.producer))
    earlier = (link.kind == "D" and link.consumer != GOAL
               and int(link.consumer) - int(link.producer) > 1)
    subject = f"{producer} earlier" if earlier else producer
    if link.consumer == GOAL:
        return _sentence(f"{subject} results in {words.fact(link.fact)}, which fulfills the goal")
    verb = "requires" if link.kind == "D" else "enables"
    return _sentence(f"{subject} results in {words.fact(link.fact)}, which {verb} "
                     f"{words.consumer(link.consumer)}")


class _Index:
    """Links grouped by consumer and by producer, so each step finds its own at once."""

    def __init__(self, links: Sequence[Link]) -> None:
        self.by_consumer: dict[Consumer, list[Link]] = {}
        self.by_producer: dict[object, list[Link]] = {}
        for link in links:
            self.by_consumer.setdefault(link.consumer, []).append(link)
            self.by_producer.setdefault(link.producer, []).append(link)

    def consumed(self, consumer: Consumer) -> list[Link]:
        return self.by_consumer.get(consumer, [])

    def produced(self, producer: object) -> list[Link]:
        return self.by_producer.get(producer, [])


def _init_sentence(
    words: _Words, index: _Index, kind: str, consumer: Consumer
) -> list[str]:
    facts = [words.fact(link.fact) for link in index.consumed(consumer)
             if link.kind == kind and link.producer == INIT]
    if not facts:
        return []
    if consumer == GOAL:
        return [_initially(facts, "fulfill", "the goal")]
    return [_initially(facts, "require" if kind == "D" else "enable", words.consumer(consumer))]


def _paragraphs(task: Task, sentences_of: Callable[[int], list[str]],
                closing: list[str]) -> list[StepExplanation]:
    result = []
    for step in task.steps:
        sentences = sentences_of(step.index) or ["Nothing in the plan's links explains this step."]
        result.append(StepExplanation(step.index, str(step), " ".join(sentences)))
    if closing:
        result.append(StepExplanation(len(task.steps), "goal", " ".join(closing)))
    return result


def explanations(explanation: Explanation, task: Task, lexicon: Lexicon) -> list[StepExplanation]:
    """One explanation per step (and one for the goal when Init alone fulfills part of it)."""
    words = _Words(task, lexicon)
    index = _Index(explanation.links)

    def sentences_of(step: int) -> list[str]:
        required = _init_sentence(words, index, "D", step)
        required += [_step_link(words, link) for link in index.consumed(step)
                     if link.kind == "D" and link.producer != INIT]
        enabled = [_step_link(words, link) for link in index.produced(step) if link.kind == "E"]
        enabled += _init_sentence(words, index, "E", step)
        return required + enabled

    return _paragraphs(task, sentences_of, _init_sentence(words, index, "E", GOAL))


def causal_explanations(explanation: Explanation, task: Task,
                        lexicon: Lexicon) -> list[StepExplanation]:
    """The standard approach: every causal link read as intended (the paper's (1) and (2))."""
    words = _Words(task, lexicon)
    as_links = [Link("E", c.producer, c.fact, c.consumer) for c in explanation.causal_links]
    index = _Index(as_links)

    def intended(link: Link) -> str:
        target = ("fulfills the goal" if link.consumer == GOAL
                  else f"enables {words.consumer(link.consumer)}")
        return _sentence(f"the robot executes {words.step(int(link.producer))} in order to "
                         f"achieve {words.fact(link.fact)}, which {target}")

    def sentences_of(step: int) -> list[str]:
        produced = [intended(link) for link in index.produced(step)]
        return produced + _init_sentence(words, index, "E", step)

    return _paragraphs(task, sentences_of, _init_sentence(words, index, "E", GOAL))

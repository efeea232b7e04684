"""The result of explaining a plan: typed, frozen values with a stable JSON form."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Literal

INIT: Literal["init"] = "init"
GOAL: Literal["goal"] = "goal"

Producer = int | Literal["init"]
Consumer = int | Literal["goal"]


def _producer_key(producer: Producer) -> tuple[int, int]:
    return (0, 0) if producer == INIT else (1, int(producer))


def _consumer_key(consumer: Consumer) -> tuple[int, int]:
    return (1, 0) if consumer == GOAL else (0, int(consumer))


@dataclass(frozen=True)
class Link:
    """An E-link (producer enables consumer) or D-link (producer's fact demands consumer).

    `fact` is in PDDL form, `(inFridge coke)` or `(not (inFridge coke))`.
    """

    kind: Literal["E", "D"]
    producer: Producer
    fact: str
    consumer: Consumer

    def sort_key(self) -> tuple[Any, ...]:
        return (_consumer_key(self.consumer), _producer_key(self.producer), self.fact, self.kind)

    def to_json(self) -> dict[str, Any]:
        return {"type": self.kind, "producer": self.producer, "fact": self.fact,
                "consumer": self.consumer}


@dataclass(frozen=True)
class CausalLink:
    """The nearest producer of a precondition or goal fact (the standard approach)."""

    producer: Producer
    fact: str
    consumer: Consumer

    def sort_key(self) -> tuple[Any, ...]:
        return (_consumer_key(self.consumer), _producer_key(self.producer), self.fact)

    def to_json(self) -> dict[str, Any]:
        return {"producer": self.producer, "fact": self.fact, "consumer": self.consumer}


@dataclass(frozen=True)
class Demander:
    """Had `fact` not held before `step`, a subsequence of the later steps reaches the goal."""

    fact: str
    step: int

    def sort_key(self) -> tuple[Any, ...]:
        return (self.step, self.fact)

    def to_json(self) -> dict[str, Any]:
        return {"fact": self.fact, "step": self.step}


@dataclass(frozen=True)
class StepExplanation:
    """The words for one step: its index, its action as in the plan, and the sentences.

    A last entry with action "goal" holds what Init alone contributes to the goal, if anything.
    """

    step: int
    action: str
    text: str

    def to_json(self) -> dict[str, Any]:
        return {"step": self.step, "action": self.action, "text": self.text}


@dataclass(frozen=True)
class Explanation:
    """Everything aspexplain computes for one valid plan; lists are sorted as in the JSON.

    When a time limit cut the search short, `undecided` holds the (fact, step) questions left
    open (such a fact is neither in `demanders` nor behind an E-link), `unexamined_steps` the
    steps none of whose facts were decided, and `undecided_steps` the steps not known to be
    superfluous or not. With `causal_only`, only the causal links were computed.
    """

    plan: tuple[str, ...]
    links: tuple[Link, ...]
    causal_links: tuple[CausalLink, ...]
    demanders: tuple[Demander, ...]
    superfluous_steps: tuple[int, ...]
    undecided: tuple[Demander, ...] = ()
    undecided_steps: tuple[int, ...] = ()
    unexamined_steps: tuple[int, ...] = ()
    causal_only: bool = False
    explanations: tuple[StepExplanation, ...] = ()
    causal_explanations: tuple[StepExplanation, ...] = ()

    @property
    def complete(self) -> bool:
        """Whether every question was decided (no time limit cut the search short)."""
        return not (self.undecided or self.undecided_steps or self.unexamined_steps)

    @property
    def e_links(self) -> tuple[Link, ...]:
        return tuple(link for link in self.links if link.kind == "E")

    @property
    def d_links(self) -> tuple[Link, ...]:
        return tuple(link for link in self.links if link.kind == "D")

    def to_json(self) -> dict[str, Any]:
        """The JSON form as a dict, not a string: `json.dumps(explanation.to_json())` gives what
        `--format json` prints (without `--step`); it holds only lists, dicts, strings and
        ints. A dict, so that callers can pick parts or add to it before dumping it."""
        data: dict[str, Any] = {"plan": list(self.plan)}
        if not self.causal_only:
            data["links"] = [link.to_json() for link in self.links]
        data["causal_links"] = [link.to_json() for link in self.causal_links]
        if not self.causal_only:
            data["demanders"] = [demander.to_json() for demander in self.demanders]
            data["superfluous_steps"] = list(self.superfluous_steps)
        if not self.complete:
            data["undecided"] = {
                "facts": [demander.to_json() for demander in self.undecided],
                "steps": list(self.unexamined_steps),
                "superfluous": list(self.undecided_steps),
            }
        data["explanations"] = [entry.to_json() for entry in self.explanations]
        return data

"""The result of explaining a plan: typed, frozen values with a stable JSON form."""

from __future__ import annotations

import heapq
from collections.abc import Iterator, Sequence
from functools import cached_property
from itertools import chain, pairwise
from typing import Any, Literal, NamedTuple, overload

INIT: Literal["init"] = "init"
GOAL: Literal["goal"] = "goal"

Producer = int | Literal["init"]
Consumer = int | Literal["goal"]


def _producer_key(producer: Producer) -> tuple[int, int]:
    return (0, 0) if producer == INIT else (1, int(producer))


def _consumer_key(consumer: Consumer) -> tuple[int, int]:
    return (1, 0) if consumer == GOAL else (0, int(consumer))


# a temporal plan's snaps (design-temporal.md 6): where a link's fact is produced and read
SNAP_ORDER = {None: 0, "start": 1, "over all": 2, "end": 3}


def snaps_json(producer_snap: str | None, consumer_snap: str | None) -> dict[str, str]:
    """A temporal plan's snaps of a link, as its JSON (and words/why.py's) keys
    (design-temporal.md 6): none for a sequential plan's."""
    shown = {}
    if producer_snap is not None:
        shown["producer_snap"] = producer_snap
    if consumer_snap is not None:
        shown["consumer_snap"] = consumer_snap
    return shown


class Link(NamedTuple):
    """An E-link (producer enables consumer) or D-link (producer's fact demands consumer).

    `fact` is in PDDL form, `(inFridge coke)` or `(not (inFridge coke))`.
    """

    kind: Literal["E", "D"]
    producer: Producer
    fact: str
    consumer: Consumer
    # a temporal plan: the snap that produces the fact ("start", "end"; None for Init and an
    # instantaneous step) and the one that reads it ("start", "over all", "end")
    producer_snap: str | None = None
    consumer_snap: str | None = None
    # no step of the plan can change the fact (a type, a connection): a link from Init that
    # the text leaves out unless asked (`--static`); JSON marks it "static": true
    static: bool = False

    def sort_key(self) -> tuple[Any, ...]:
        return (_consumer_key(self.consumer), SNAP_ORDER[self.consumer_snap],
                _producer_key(self.producer), SNAP_ORDER[self.producer_snap], self.fact,
                self.kind)

    def to_json(self) -> dict[str, Any]:
        return {"type": self.kind, "producer": self.producer, "fact": self.fact,
                "consumer": self.consumer, **snaps_json(self.producer_snap, self.consumer_snap),
                **({"static": True} if self.static else {})}


class StepSpan(Sequence[int]):
    """Steps in plan order, as the slice `steps[start:stop]` of a tuple that is not copied.

    One fact's achievers are shared by all the consumers of that fact, so a group of
    producers costs the same whether one step or thousands re-produced the fact.
    """

    __slots__ = ("_start", "_steps", "_stop")

    def __init__(self, steps: tuple[int, ...], start: int = 0, stop: int | None = None) -> None:
        self._steps = steps
        self._start = start
        self._stop = len(steps) if stop is None else stop

    def __len__(self) -> int:
        return max(self._stop - self._start, 0)

    @overload
    def __getitem__(self, index: int) -> int: ...
    @overload
    def __getitem__(self, index: slice) -> tuple[int, ...]: ...
    def __getitem__(self, index: int | slice) -> int | tuple[int, ...]:
        if isinstance(index, slice):
            return tuple(self)[index]
        if index < 0:
            index += len(self)
        if not 0 <= index < len(self):
            raise IndexError("step span index out of range")
        return self._steps[self._start + index]

    def __iter__(self) -> Iterator[int]:
        for i in range(self._start, self._stop):
            yield self._steps[i]

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Sequence):
            return NotImplemented
        return len(self) == len(other) and all(a == b for a, b in zip(self, other, strict=True))

    def __hash__(self) -> int:
        return hash(tuple(self))

    def __repr__(self) -> str:
        return f"StepSpan({tuple(self)!r})"


class LinkGroup(NamedTuple):
    """Every link of one kind that carries `fact` to `consumer`: one from Init when `init`,
    and one from each of `steps` (in plan order). A fact re-produced by many steps is one
    group per consumer, which keeps explanations linear in the plan; `links()` spells it out.
    """

    kind: Literal["E", "D"]
    fact: str
    consumer: Consumer
    init: bool
    steps: Sequence[int]
    # a temporal plan: the snap of the consumer that reads the fact, and of each of `steps`
    # that produces it (design-temporal.md 6); a step may produce it at both
    consumer_snap: str | None = None
    producer_snaps: tuple[str | None, ...] = ()
    static: bool = False  # no step can change the fact: only Init produces it (Link.static)

    @property
    def producers(self) -> tuple[Producer, ...]:
        return ((INIT,) if self.init else ()) + tuple(self.steps)

    def links(self) -> Iterator[Link]:
        if self.init:
            yield Link(self.kind, INIT, self.fact, self.consumer, None, self.consumer_snap,
                       self.static)
        if not self.producer_snaps:
            for step in self.steps:
                yield Link(self.kind, step, self.fact, self.consumer)
            return
        for step, snap in zip(self.steps, self.producer_snaps, strict=True):
            yield Link(self.kind, step, self.fact, self.consumer, snap, self.consumer_snap)

    def sort_key(self) -> tuple[Any, ...]:
        return (_consumer_key(self.consumer), SNAP_ORDER[self.consumer_snap], self.fact,
                self.kind)


class CausalLink(NamedTuple):
    """The nearest producer of a precondition or goal fact (the standard approach)."""

    producer: Producer
    fact: str
    consumer: Consumer
    producer_snap: str | None = None
    consumer_snap: str | None = None

    def sort_key(self) -> tuple[Any, ...]:
        return (_consumer_key(self.consumer), SNAP_ORDER[self.consumer_snap],
                _producer_key(self.producer), SNAP_ORDER[self.producer_snap], self.fact)

    def to_json(self) -> dict[str, Any]:
        return {"producer": self.producer, "fact": self.fact, "consumer": self.consumer,
                **snaps_json(self.producer_snap, self.consumer_snap)}


class Demander(NamedTuple):
    """Had `fact` not held before `step`, a subsequence of the later steps reaches the goal."""

    fact: str
    step: int

    def sort_key(self) -> tuple[Any, ...]:
        return (self.step, self.fact)

    def to_json(self) -> dict[str, Any]:
        return {"fact": self.fact, "step": self.step}


class Sentence(NamedTuple):
    """One sentence of an explanation, the links it words and the objects it mentions.

    `links` are the link groups it words (for the causal contrast, causal links), in JSON one
    entry per group with its producers listed: a fact that many steps re-produce is said in
    each producer's paragraph, and its links spelled out there would make JSON quadratic.
    `referents` are the objects of its fact(s) and steps, in the order they first appear, so
    that a robot can point at them while it speaks.
    """

    text: str
    links: tuple[LinkGroup | CausalLink, ...] = ()
    referents: tuple[str, ...] = ()

    def mentions(self, name: str) -> bool:
        """Whether the sentence's facts or steps name object `name` (case-insensitively)."""
        return name.lower() in (referent.lower() for referent in self.referents)

    def to_json(self) -> dict[str, Any]:
        links = [{**link, "producers": list(link["producers"])} for link in self._links_json()]
        return {"text": self.text, "links": links, "referents": list(self.referents)}

    def json_stream(self) -> dict[str, Any]:
        """`to_json()` with its links and their producers as iterators (for jsontext.write):
        a summary's sentence can name thousands of groups of thousands of producers."""
        return {"text": self.text, "links": self._links_json(),
                "referents": list(self.referents)}

    def _links_json(self) -> Iterator[dict[str, Any]]:
        for entry in self.links:
            if isinstance(entry, LinkGroup):
                shown: dict[str, Any] = {
                    "type": entry.kind, "fact": entry.fact, "consumer": entry.consumer,
                    "producers": chain((INIT,) if entry.init else (), entry.steps)}
                if entry.consumer_snap is not None:
                    shown["consumer_snap"] = entry.consumer_snap
                if entry.producer_snaps:
                    shown["producer_snaps"] = list(entry.producer_snaps)
                if entry.static:
                    shown["static"] = True
                yield shown
            else:
                yield {"fact": entry.fact, "consumer": entry.consumer,
                       "producers": iter((entry.producer,)),
                       **snaps_json(entry.producer_snap, entry.consumer_snap)}


class StepExplanation(NamedTuple):
    """The words for one step: its index, its action as in the plan, and the sentences.

    A last entry with action "goal" holds what Init alone contributes to the goal, if anything.
    `text` is the sentences joined; `sentences` keeps them apart with their links.
    """

    step: int
    action: str
    text: str
    sentences: tuple[Sentence, ...] = ()
    when: str = ""  # a temporal plan's step: its times, from start to end (in the heading only)

    def to_json(self) -> dict[str, Any]:
        return {"step": self.step, "action": self.action, "text": self.text,
                "sentences": [sentence.to_json() for sentence in self.sentences]}

    def json_stream(self) -> dict[str, Any]:
        """`to_json()` with iterators for its sentences and their links (jsontext.write)."""
        return {"step": self.step, "action": self.action, "text": self.text,
                "sentences": (sentence.json_stream() for sentence in self.sentences)}


class Scheduled(NamedTuple):
    """When a step of a temporal plan runs: its start and end, as decimal strings."""

    step: int
    start: str
    end: str

    def to_json(self) -> dict[str, Any]:
        return {"step": self.step, "start": self.start, "end": self.end}


class _ExplanationFields(NamedTuple):
    plan: tuple[str, ...]
    link_groups: tuple[LinkGroup, ...]
    causal_links: tuple[CausalLink, ...]
    demanders: tuple[Demander, ...]
    superfluous_steps: tuple[int, ...]
    undecided: tuple[Demander, ...] = ()
    undecided_steps: tuple[int, ...] = ()
    unexamined_steps: tuple[int, ...] = ()
    causal_only: bool = False
    explanations: tuple[StepExplanation, ...] = ()
    causal_explanations: tuple[StepExplanation, ...] = ()
    schedule: tuple[Scheduled, ...] = ()  # a temporal plan's times (design-temporal.md 6)


class Explanation(_ExplanationFields):
    """Everything aspexplain computes for one valid plan; lists are sorted as in the JSON.

    When a time limit cut the search short, `undecided` holds the (fact, step) questions left
    open (such a fact is neither in `demanders` nor behind an E-link), `unexamined_steps` the
    steps none of whose facts were decided, and `undecided_steps` the steps not known to be
    superfluous or not. With `causal_only`, only the causal links were computed.

    A named tuple of those, as every value here, with a __dict__ beside it for `links`, which
    is spelled out once (a subclass without __slots__): `_replace` makes a new one.
    """

    @property
    def complete(self) -> bool:
        """Whether every question was decided (no time limit cut the search short)."""
        return not (self.undecided or self.undecided_steps or self.unexamined_steps)

    @cached_property
    def links(self) -> tuple[Link, ...]:
        """Every E-link and D-link, one per producer, sorted by consumer, producer and fact.

        Spelled out from `link_groups` on first use: a plan that re-produces one fact many
        times can have producers times consumers links. `iter_links()` gives them one at a
        time instead, without keeping them.
        """
        return tuple(self.iter_links())

    def iter_links(self) -> Iterator[Link]:
        """The links of `links`, in its order, made one at a time from `link_groups`.

        What `--format json` writes: the spelled-out links can be quadratic in the plan (2,000
        toggles, 2 million links, took 3.8 GB as a tuple), the groups are linear. A consumer's
        groups each give their links in producer order (Init, then steps in plan order), so a
        merge of them is that consumer's links sorted, holding one link per group; groups
        whose steps are not in plan order (made by hand) are sorted instead.
        """
        by_consumer: dict[tuple[Consumer, str | None], list[LinkGroup]] = {}
        for group in self.link_groups:
            by_consumer.setdefault((group.consumer, group.consumer_snap), []).append(group)
        ascending: dict[int, bool] = {}  # by id of a StepSpan's shared tuple, checked once
        for consumer in sorted(by_consumer, key=lambda c: (_consumer_key(c[0]),
                                                           SNAP_ORDER[c[1]])):
            groups = by_consumer[consumer]
            if all(_in_plan_order(group.steps, ascending) for group in groups):
                yield from heapq.merge(*(group.links() for group in groups), key=Link.sort_key)
            else:
                yield from sorted((link for group in groups for link in group.links()),
                                  key=Link.sort_key)

    @property
    def e_links(self) -> tuple[Link, ...]:
        return tuple(link for link in self.links if link.kind == "E")

    @property
    def d_links(self) -> tuple[Link, ...]:
        return tuple(link for link in self.links if link.kind == "D")

    def step(self, index: int) -> StepExplanation:
        """The explanation of step `index` (from 0), for a robot that explains each step just
        before or after it executes it; IndexError for a step the plan does not have."""
        if not 0 <= index < len(self.plan):
            raise IndexError(f"step {index}: the plan has steps 0 to {len(self.plan) - 1}"
                             if self.plan else f"step {index}: the plan has no steps")
        return self.explanations[index]

    def to_json(self) -> dict[str, Any]:
        """The JSON form as a dict, not a string: `json.dumps(explanation.to_json())` gives what
        `--format json` prints (without `--step`); it holds only lists, dicts, strings and
        ints. A dict, so that callers can pick parts or add to it before dumping it."""
        return self._json(stream=False)

    def json_stream(self) -> dict[str, Any]:
        """`to_json()` with its arrays of links and of explanations as iterators, each item
        made as `jsontext.write` reaches it and dropped once written: the links come from
        `iter_links()`, so `links` is never spelled out. Each iterator can be read once."""
        return self._json(stream=True)

    def _json(self, stream: bool) -> dict[str, Any]:
        data: dict[str, Any] = {"plan": list(self.plan)}
        if self.schedule:
            data["schedule"] = [entry.to_json() for entry in self.schedule]
        if not self.causal_only:
            links = (link.to_json() for link in self.iter_links())
            data["links"] = links if stream else list(links)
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
        data["explanations"] = ((entry.json_stream() for entry in self.explanations) if stream
                                else [entry.to_json() for entry in self.explanations])
        return data


def _in_plan_order(steps: Sequence[int], checked: dict[int, bool]) -> bool:
    """Whether `steps` ascend, as a merge of link groups needs; a StepSpan is a slice of a
    tuple that many groups share, so that tuple is checked once (in `checked`)."""
    if isinstance(steps, StepSpan):
        shared = steps._steps
        if id(shared) not in checked:
            checked[id(shared)] = all(a <= b for a, b in pairwise(shared))
        return checked[id(shared)]
    return all(a <= b for a, b in pairwise(steps))

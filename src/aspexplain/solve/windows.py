"""The links as the encodings give them (link_windows.lp), read back from the atoms' text.

solver.py runs the encoding and hands over each shown atom as text; nothing here needs
clingo. Reading the text rather than a symbol's arguments matters: each argument, name and
number of a clingo.Symbol is a call into clingo, and a long plan's links are hundreds of
thousands of them. A fact's term text is what instance.py wrote (clingo prints a string term
as it was quoted).
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

from aspexplain.solve.instance import fact_term
from aspexplain.task.model import Fact, Task

INIT_PRODUCER = -1  # how an Init producer comes back from the encodings


class RawLink(NamedTuple):
    """A link as the encodings give it: producer -1 is Init; consumer len(plan) is the goal."""

    producer: int
    fact: Fact
    consumer: int


class Windows(NamedTuple):
    """The links as the encodings give them (link_windows.lp).

    `e` and `d` map (fact, consumer) to the last step before the consumer that made the fact
    false (None: no step did); the producers are the steps after it that make the fact, and
    init when (fact, consumer) is in `from_init`.
    """

    e: dict[tuple[Fact, int], int | None]
    d: dict[tuple[Fact, int], int | None]
    from_init: frozenset[tuple[Fact, int]]
    causal: frozenset[RawLink]


def _parts(text: str) -> tuple[str, str, list[str]]:
    """An atom's name, the text of its fact argument, and the texts of the other arguments:
    for causal_link(P,F,T), of P and T; for e_window(F,T,L) and d_window(F,T,L), of T and L;
    for from_init(F,T), of T."""
    name, _, inner = text.partition("(")
    inner = inner[:-1]
    if name == "causal_link":
        producer, _, inner = inner.partition(",")
        fact, consumer = inner.rsplit(",", 1)
        return name, fact, [producer, consumer]
    fact, *rest = inner.rsplit(",", 2 if name.endswith("window") else 1)
    return name, fact, rest


def read_windows(task: Task, atoms: Iterable[str]) -> Windows:
    """The Windows of link_windows.lp's shown atoms, given as text."""
    facts: dict[str, Fact] = {}
    for atom in task.atoms:
        for positive in (True, False):
            fact = Fact(atom, positive)
            facts[fact_term(fact)] = fact
    windows: dict[str, dict[tuple[Fact, int], int | None]] = {"e_window": {}, "d_window": {}}
    from_init: set[tuple[Fact, int]] = set()
    causal: set[RawLink] = set()
    for text in atoms:
        name, fact_text, rest = _parts(text)
        if name == "causal_link":
            producer = INIT_PRODUCER if rest[0] == "init" else int(rest[0])
            causal.add(RawLink(producer, facts[fact_text], int(rest[1])))
            continue
        fact, consumer = facts[fact_text], int(rest[0])
        if name == "from_init":
            from_init.add((fact, consumer))
        else:
            windows[name][fact, consumer] = None if rest[1] == "#inf" else int(rest[1])
    return Windows(windows["e_window"], windows["d_window"], frozenset(from_init),
                   frozenset(causal))


class TemporalLink(NamedTuple):
    """A link of a temporal plan as asp/temporal_links.lp gives it: `producer` a happening
    number (None: Init); `consumer` (step, snap) with snap start, end, at or all, or None for
    the goal. A D-link's consumer is the start (or the only snap) of its step."""

    kind: str  # "E", "D" or "causal"
    producer: int | None
    fact: Fact
    consumer: tuple[int, str] | None


TemporalLinks = list[TemporalLink]


def read_temporal_links(task: Task, atoms: Iterable[str]) -> TemporalLinks:
    """The links of temporal_links.lp's shown atoms, given as text."""
    facts: dict[str, Fact] = {}
    for atom in task.atoms:
        for positive in (True, False):
            fact = Fact(atom, positive)
            facts[fact_term(fact)] = fact
    kinds = {"e_link": "E", "d_link": "D", "causal_link": "causal"}
    links: TemporalLinks = []
    for text in atoms:
        name, _, inner = text.partition("(")
        producer_text, _, rest = inner[:-1].partition(",")
        fact_text, consumer_text = _split_consumer(rest)
        producer = None if producer_text == "init" else int(producer_text)
        consumer: tuple[int, str] | None
        if name == "d_link":
            step = int(consumer_text)
            snap = "at" if task.steps[step].end is None else "start"
            consumer = (step, snap)
        elif consumer_text == "goal":
            consumer = None
        else:
            step_text, snap = consumer_text[2:-1].split(",")
            consumer = (int(step_text), snap)
        links.append(TemporalLink(kinds[name], producer, facts[fact_text], consumer))
    return links


def _split_consumer(text: str) -> tuple[str, str]:
    """`pos("(a b)"),c(1,start)` into the fact's text and the consumer's."""
    if text.endswith(")") and text.rfind(",c(") > 0:
        cut = text.rfind(",c(")
        return text[:cut], text[cut + 1:]
    fact, _, consumer = text.rpartition(",")
    return fact, consumer

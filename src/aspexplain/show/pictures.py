"""What a picture of the plan draws: one arc per link, labelled with the fact's phrase.

Shared by the Graphviz graph (`dot.py`) and the HTML report's timeline (`timeline.py`), so both
draw the same links with the same words. An arc goes from its producer (Init or a step) to its
consumer (a step or the goal), as in `Explanation.links`.

A plan that re-produces one fact many times can have producers times consumers links (2,000
toggles: 2 million), more than any picture can hold. Past `MAX_DRAWN_LINKS`, each link group
(one fact, one consumer) is drawn as one arc from its nearest producer, and the arc counts the
producers it stands for.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import Literal, NamedTuple

from aspexplain.explanation import INIT, Consumer, Explanation, Producer
from aspexplain.task.model import Fact, Task
from aspexplain.words.lexicon import Lexicon

# links drawn one by one up to this many; visitall p06 (1,130 steps) has 13,371
MAX_DRAWN_LINKS = 40_000

Kind = Literal["E", "D", "C"]  # C: a causal link, the standard approach's reading
KIND_NAMES = {"E": "E-link", "D": "D-link", "C": "causal link"}

Phrases = Callable[[str], str]


class Arc(NamedTuple):
    """One link as drawn: `fact` in PDDL form, `phrase` its words from the lexicon.

    `producers` is how many producers of the group this arc stands for: 1, unless the plan
    had too many links to draw one by one.
    """

    kind: Kind
    producer: Producer
    fact: str
    consumer: Consumer
    phrase: str
    producers: int = 1
    # a temporal plan: the snaps, as in Link (design-temporal.md 6)
    producer_snap: str | None = None
    consumer_snap: str | None = None


def fact_phrases(task: Task, lexicon: Lexicon) -> Phrases:
    """The lexicon's phrase for a fact given in PDDL form, each worded once."""
    facts = {str(Fact(atom, positive)): Fact(atom, positive)
             for atom in task.atoms for positive in (True, False)}
    worded: dict[str, str] = {}

    def phrase(fact: str) -> str:
        if fact not in worded:
            worded[fact] = lexicon.fact(facts[fact])
        return worded[fact]

    return phrase


def link_count(explanation: Explanation) -> int:
    """How many E- and D-links there are, without spelling them out."""
    return sum(len(group.producers) for group in explanation.link_groups)


def link_arcs(explanation: Explanation, phrase: Phrases,
              limit: int = MAX_DRAWN_LINKS) -> tuple[list[Arc], bool]:
    """The E- and D-links as arcs, in `Explanation.links` order, and whether they had to be
    condensed to one arc per group (more than `limit` links)."""
    if link_count(explanation) <= limit:
        return [Arc(link.kind, link.producer, link.fact, link.consumer, phrase(link.fact), 1,
                    link.producer_snap, link.consumer_snap)
                for link in explanation.links], False
    arcs = []
    for group in explanation.link_groups:  # sorted by consumer, then fact
        nearest: Producer = group.steps[-1] if group.steps else INIT
        snap = group.producer_snaps[-1] if group.producer_snaps and group.steps else None
        arcs.append(Arc(group.kind, nearest, group.fact, group.consumer, phrase(group.fact),
                        len(group.producers), snap, group.consumer_snap))
    return arcs, True


def causal_arcs(explanation: Explanation, phrase: Phrases) -> list[Arc]:
    """The causal links as arcs, in `Explanation.causal_links` order."""
    return [Arc("C", link.producer, link.fact, link.consumer, phrase(link.fact), 1,
                link.producer_snap, link.consumer_snap)
            for link in explanation.causal_links]


def node_name(end: Producer | Consumer) -> str:
    """"init", "goal" or the step number: how pictures and the report's DOM name a node."""
    return str(end)


def snap_node(end: Producer | Consumer, snap: str | None) -> str:
    """A temporal plan's node of a step's snap: "3" (instantaneous), "3-start", "3-end"; an
    invariant ("over all") is drawn to the end of its step."""
    if snap is None:
        return str(end)
    return f"{end}-{'end' if snap in ('end', 'over all') else 'start'}"


def by_ends(arcs: Iterable[Arc]) -> dict[tuple[Kind, str, str], list[Arc]]:
    """Arcs of one kind between the same two nodes, in order: drawn side by side."""
    bundles: dict[tuple[Kind, str, str], list[Arc]] = {}
    for arc in arcs:
        key = (arc.kind, snap_node(arc.producer, arc.producer_snap),
               snap_node(arc.consumer, arc.consumer_snap))
        bundles.setdefault(key, []).append(arc)
    return bundles

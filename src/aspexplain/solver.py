"""The one module that talks to clingo: ground the encodings on an instance, read the answers.

Everything it returns is plain typed Python (facts, step numbers); no `clingo.Symbol` leaves it.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import clingo

from aspexplain.encodings import encoding
from aspexplain.instance import fact_term
from aspexplain.relevance import consumed_after, follows_droppable, needs_search
from aspexplain.task import Atom, Fact, Task

log = logging.getLogger("aspexplain.clingo")

INIT_PRODUCER = -1  # how an Init producer comes back from the encodings


@dataclass(frozen=True)
class RawLink:
    """A link as the encodings give it: producer -1 is Init; consumer len(plan) is the goal."""

    producer: int
    fact: Fact
    consumer: int


@dataclass(frozen=True)
class Solution:
    demanders: frozenset[tuple[Fact, int]]
    e_links: frozenset[RawLink]
    d_links: frozenset[RawLink]
    causal_links: frozenset[RawLink]
    superfluous_steps: frozenset[int]


def _on_message(code: clingo.MessageCode, message: str) -> None:
    # An unsafe or ill-formed program, or an undefined atom, is a bug of ours: tests fail on it.
    log.warning("clingo %s: %s", code.name, message.strip())


def _control(arguments: list[str], root: Path, instance: str) -> clingo.Control:
    control = clingo.Control(arguments, logger=_on_message)
    control.load(str(root))
    control.add("base", [], instance)
    control.ground([("base", [])])
    return control


class _Reader:
    """Turns the encodings' symbols back into the task's typed values."""

    def __init__(self, task: Task) -> None:
        self.atoms: dict[str, Atom] = {str(a): a for a in task.atoms}

    def fact(self, symbol: clingo.Symbol) -> Fact:
        return Fact(self.atoms[symbol.arguments[0].string], symbol.name == "pos")

    def link(self, symbol: clingo.Symbol) -> RawLink:
        producer, fact, consumer = symbol.arguments
        number = INIT_PRODUCER if producer.type == clingo.SymbolType.Function else producer.number
        return RawLink(number, self.fact(fact), consumer.number)


def demanders(task: Task, instance: str, shortcuts: bool = True) -> frozenset[tuple[Fact, int]]:
    """Decide every candidate (fact, step), by one solve call under the assumption negate(F,T).

    With `shortcuts`, first ask per step whether it is droppable, and settle with that answer
    the candidates `relevance` shows it decides; without, search every candidate.
    """
    reader = _Reader(task)
    control = _control([], encoding("demanders.lp"), instance)
    by_step: dict[int, list[clingo.Symbol]] = {}
    for atom in control.symbolic_atoms.by_signature("negate", 2):
        by_step.setdefault(atom.symbol.arguments[1].number, []).append(atom.symbol)
    consumed = consumed_after(task)
    found: set[tuple[Fact, int]] = set()
    for step in sorted(by_step):
        null = clingo.Function("negate", [clingo.Function("none"), clingo.Number(step)])
        droppable = control.solve(assumptions=[(null, True)]).satisfiable if shortcuts else False
        for candidate in sorted(by_step[step], key=str):
            if candidate == null:
                continue
            fact = reader.fact(candidate.arguments[0])
            if shortcuts and follows_droppable(fact, consumed[step]):
                decided = droppable
            elif shortcuts and not droppable and not needs_search(fact, consumed[step]):
                decided = False
            else:
                decided = control.solve(assumptions=[(candidate, True)]).satisfiable
            if decided:
                found.add((fact, step))
    return frozenset(found)


def _single_model(control: clingo.Control) -> list[clingo.Symbol]:
    symbols: list[clingo.Symbol] = []

    def keep(model: clingo.Model) -> None:
        symbols[:] = model.symbols(shown=True)

    result = control.solve(on_model=keep)
    if not result.satisfiable:
        raise RuntimeError("the encoding has no answer set: a bug in aspexplain's encodings")
    return symbols


def links(
    task: Task, instance: str, found: frozenset[tuple[Fact, int]]
) -> dict[str, frozenset[RawLink]]:
    """E-links, D-links and causal links, given the demanders."""
    reader = _Reader(task)
    demander_facts = "".join(f"demander({fact_term(f)},{t}).\n" for f, t in sorted(found))
    control = _control([], encoding("links.lp"), instance + demander_facts)
    grouped: dict[str, set[RawLink]] = {"e_link": set(), "d_link": set(), "causal_link": set()}
    for symbol in _single_model(control):
        grouped[symbol.name].add(reader.link(symbol))
    return {name: frozenset(values) for name, values in grouped.items()}


def superfluous_steps(instance: str) -> frozenset[int]:
    """Steps some valid subsequence of the plan omits (brave consequences)."""
    control = _control(["--enum-mode=brave", "--models=0"], encoding("superfluous.lp"), instance)
    return frozenset(symbol.arguments[0].number for symbol in _single_model(control))


def solve(task: Task, instance: str, shortcuts: bool = True) -> Solution:
    """Demanders first (they are input to the links), then links and superfluous steps."""
    found = demanders(task, instance, shortcuts)
    grouped = links(task, instance, found)
    return Solution(
        demanders=found,
        e_links=grouped["e_link"],
        d_links=grouped["d_link"],
        causal_links=grouped["causal_link"],
        superfluous_steps=superfluous_steps(instance),
    )

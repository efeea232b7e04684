"""Answers to "why this step?": witnesses and counterfactuals on an explanation, and
everything about one step (`aspexplain why`).

`counterfactuals` gives each step's counterfactual sentences (src/aspexplain/counterfactual.py),
one per demander, in the order the step's D-links are worded. `with_witnesses` adds each
demander's and D-link's witness to the JSON. `answer` gathers, for one step: its D-links with
witness and sentence, its E-links in and out, whether it is superfluous (and then a valid plan
without it), what breaks when it alone is removed (VAL's wording, from validate.py), and the
goal facts it serves through chains of E-links (src/aspexplain/chains.py).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any, NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.decide.witness import Witnesses, witnesses
from aspexplain.errors import InvalidPlanError, UsageError
from aspexplain.explanation import (
    GOAL,
    INIT,
    Consumer,
    Explanation,
    LinkGroup,
    Producer,
    Sentence,
    snaps_json,
)
from aspexplain.solve import solver
from aspexplain.solve.instance import instance_facts
from aspexplain.task.model import Fact, Task
from aspexplain.task.validate import validate
from aspexplain.words.chains import goal_facts_served
from aspexplain.words.counterfactual import counterfactual
from aspexplain.words.lexicon import Lexicon


def fact_index(task: Task) -> dict[str, Fact]:
    """Facts by their PDDL form, as the explanation writes them."""
    return {str(Fact(atom, positive)): Fact(atom, positive) for atom in task.atoms
            for positive in (True, False)}


def demander_witnesses(task: Task, explanation: Explanation, shortest: bool = False,
                       deadline: Deadline | None = None, step: int | None = None) -> Witnesses:
    """A witness for each demander of the explanation (of `step` only, when given)."""
    facts = fact_index(task)
    return witnesses(task, instance_facts(task),
                     [(facts[d.fact], d.step) for d in explanation.demanders
                      if step is None or d.step == step], shortest, deadline)


def _d_groups(explanation: Explanation, step: int) -> list[LinkGroup]:
    """The D-link groups step consumes, in the order they are worded: from Init first."""
    groups = [g for g in explanation.link_groups if g.kind == "D" and g.consumer == step]
    return sorted(groups, key=lambda g: (not g.init, g.steps[0] if g.steps else -1, g.fact))


def counterfactuals(explanation: Explanation, task: Task, lexicon: Lexicon,
                    found: Witnesses) -> dict[int, list[Sentence]]:
    """Each step's counterfactual sentences, one per demander that has a witness (but not for
    a fact no step can change: nothing could have made it otherwise), each with its D-link
    group and the objects of its fact and witness steps."""
    facts = fact_index(task)
    sentences: dict[int, list[Sentence]] = {}
    for step in range(len(task.steps)):
        for group in _d_groups(explanation, step):
            fact = facts[group.fact]
            if (fact, step) not in found or group.static:
                continue
            witness = found[fact, step]
            text = counterfactual(task, lexicon, fact, step, witness, group.init)
            objects = [*fact.atom.args, *(a for j in witness for a in task.steps[j].args)]
            sentences.setdefault(step, []).append(
                Sentence(text, (group,), tuple(dict.fromkeys(objects))))
    return sentences


def with_counterfactuals(explanation: Explanation, sentences: dict[int, list[Sentence]]
                         ) -> Explanation:
    """The explanation with each step's counterfactual sentences after its paragraph."""
    entries = tuple(
        entry._replace(text=" ".join([entry.text, *(s.text for s in sentences[entry.step])]),
                sentences=(*entry.sentences, *sentences[entry.step]))
        if entry.action != "goal" and entry.step in sentences else entry
        for entry in explanation.explanations)
    return explanation._replace(explanations=entries)


def with_witnesses(data: dict[str, Any], task: Task, found: Witnesses) -> dict[str, Any]:
    """The JSON with a "witness" (step numbers) in each demander and D-link; `data`'s links
    may be a list or an iterator (then the witnesses are added as it is read)."""
    facts = fact_index(task)

    def witness(fact: str, step: Consumer) -> list[int] | None:
        kept = found.get((facts[fact], int(step)))
        return None if kept is None else list(kept)

    def with_witness(link: dict[str, Any]) -> dict[str, Any]:
        if link["type"] == "D":
            link["witness"] = witness(link["fact"], link["consumer"])
        return link

    for demander in data.get("demanders", []):
        demander["witness"] = witness(demander["fact"], demander["step"])
    if "links" in data:  # links made one at a time (render.json_stream) stay so
        links = map(with_witness, data["links"])
        data["links"] = links if isinstance(data["links"], Iterator) else list(links)
    return data


def _tokens(text: str) -> list[str]:
    """A step's text as case-insensitive tokens, however it is spaced: '( Serve  COKE)'."""
    return text.replace("(", " ( ").replace(")", " ) ").lower().split()


def step_number(task: Task, text: str) -> int:
    """STEP of `aspexplain why`: a number, or a step's text that names exactly one step."""
    steps = len(task.steps)
    if text.strip().isdigit():
        number = int(text)
        if number < steps:
            return number
        raise UsageError(f"step {number}: the plan's steps are 0 to {steps - 1}" if steps
                         else f"step {number}: the plan has no steps")
    wanted = _tokens(text)
    matches = [s.index for s in task.steps if _tokens(str(s)) == wanted]
    if len(matches) == 1:
        return matches[0]
    if matches:
        listed = ", ".join(str(m) for m in matches)
        raise UsageError(f"step '{text}' is steps {listed} of the plan: give its number")
    raise UsageError(f"step '{text}' is neither a step number nor a step of the plan")


class Answer(NamedTuple):
    """Everything about one step of a plan; see the module docstring."""

    step: int
    action: str
    text: str
    d_links: tuple[dict[str, Any], ...]
    e_links_in: tuple[dict[str, Any], ...]
    e_links_out: tuple[dict[str, Any], ...]
    superfluous: bool
    plan_without: tuple[str, ...] | None
    without_alone: str | None  # what fails when the step alone is removed; None: nothing
    goal_facts: tuple[str, ...]
    when: str = ""  # a temporal plan's step: its times (in the heading only)

    def to_json(self) -> dict[str, Any]:
        return {"step": self.step, "action": self.action, "text": self.text,
                "d_links": list(self.d_links), "e_links_in": list(self.e_links_in),
                "e_links_out": list(self.e_links_out), "superfluous": self.superfluous,
                "plan_without": None if self.plan_without is None else list(self.plan_without),
                "without_alone": self.without_alone, "goal_facts_served": list(self.goal_facts)}


def _without(task: Task, step: int) -> str | None:
    """VAL's message for the plan without `step` (None when that plan is valid)."""
    rest = tuple(s for s in task.steps if s.index != step)
    try:
        validate(task._replace(steps=rest), "")
    except InvalidPlanError as error:
        return error.message
    return None


def answer(explanation: Explanation, task: Task, lexicon: Lexicon, step: int,
           found: Witnesses) -> Answer:
    """The answer to "why this step?" for `step` of an explanation with witnesses `found`."""
    facts = fact_index(task)
    d_links = []
    for group in _d_groups(explanation, step):
        fact = facts[group.fact]
        kept = found.get((fact, step))
        sentence = (None if kept is None or group.static
                    else counterfactual(task, lexicon, fact, step, kept, group.init))
        snaps = ((None,) if group.init else ()) + tuple(group.producer_snaps or
                                                         (None,) * len(group.steps))
        d_links += [{"producer": producer, "fact": group.fact,
                     "witness": None if kept is None else list(kept),
                     "counterfactual": sentence, **snaps_json(snap, None)}
                    for producer, snap in zip(group.producers, snaps, strict=True)]
    e_in: list[dict[str, Any]] = []
    e_out: list[dict[str, Any]] = []
    for link in explanation.iter_links():  # one pass, not `e_links`: the links of a repeated
        if link.kind == "E":               # plan spelled out can take gigabytes
            if link.consumer == step:
                e_in.append({"producer": link.producer, "fact": link.fact,
                             **snaps_json(link.producer_snap, link.consumer_snap)})
            if link.producer == step:
                e_out.append({"fact": link.fact, "consumer": link.consumer,
                              **snaps_json(link.producer_snap, link.consumer_snap)})
    superfluous = step in explanation.superfluous_steps
    plan_without = None
    if superfluous:
        kept_steps = solver.subsequence_without(instance_facts(task, flips=()), step)
        plan_without = tuple(str(task.steps[j]) for j in kept_steps)
    entry = next(e for e in explanation.explanations if e.step == step and e.action != "goal")
    return Answer(step, str(task.steps[step]), entry.text, tuple(d_links), tuple(e_in),
                  tuple(e_out), superfluous, plan_without, _without(task, step),
                  tuple(sorted(goal_facts_served(explanation)[step])), entry.when)


def _link_text(producer: Producer, fact: str, consumer: Consumer, plan: tuple[str, ...],
               link: dict[str, Any] | None = None) -> str:
    link = link or {}

    def name(point: Producer | Consumer, snap: str | None) -> str:
        named = str(point) if point in (INIT, GOAL) else f"{point} {plan[int(point)]}"
        return named if snap is None else f"{snap} of {named}"

    return (f"{name(producer, link.get('producer_snap'))} -> {fact} -> "
            f"{name(consumer, link.get('consumer_snap'))}")


def answer_text(found: Answer, plan: tuple[str, ...]) -> str:
    """`aspexplain why` as text: the step's paragraph, then one section per question."""
    heading = f"{found.step} {found.action}" + (f" {found.when}" if found.when else "")
    lines = [heading, found.text, "", "Why it is there (D-links):"]
    if not found.d_links:
        lines.append("  nothing demands it")
    for link in found.d_links:
        lines.append("  " + _link_text(link["producer"], link["fact"], found.step, plan, link))
        if link["witness"] is not None:
            witness = ", ".join(f"{j} {plan[j]}" for j in link["witness"]) or "no step"
            lines.append(f"    witness: {witness}")
            if link["counterfactual"] is not None:  # none for a fact no step changes
                lines.append(f"    {link['counterfactual']}")
    lines.append("What it needs (E-links in):")
    lines += [f"  {_link_text(e['producer'], e['fact'], found.step, plan, e)}"
              for e in found.e_links_in] or ["  nothing"]
    lines.append("What it makes possible (E-links out):")
    lines += [f"  {_link_text(found.step, e['fact'], e['consumer'], plan, e)}"
              for e in found.e_links_out] or ["  nothing"]
    if found.superfluous and found.plan_without is not None:
        lines.append("Superfluous: yes; a valid plan without it:")
        lines += [f"  {action}" for action in found.plan_without] or ["  (the empty plan)"]
    else:
        lines.append("Superfluous: no")
    lines.append("Without this step alone: "
                 + (found.without_alone or "the plan is still valid"))
    lines.append("Goal facts it serves (chains of E-links): "
                 + (", ".join(found.goal_facts) or "none"))
    return "\n".join(lines) + "\n"

"""A summary of the whole plan, made from E-links and D-links only (`explain --summary`).

The paper (Sect. IV-D) leaves open how to summarize a plan: chaining causal links gives false
transitive claims ("Serving coke achieves there being coke in the fridge", its (10)). This
project's answer:

- Step A *serves* goal fact g when a chain of E-links leads from A to (g, Goal)
  (`aspexplain.words.chains`). For each goal fact, in the problem's order, one sentence names every
  step that serves it, the intermediate ones folded in: "Asking a human to open the lab door
  and moving from the office to the lab lead to being in the lab." Goal facts served by the
  same steps share a sentence; one that only Init gives "holds initially". When more than
  NAMED steps serve one, the sentence names the steps that give the fact to the goal and
  counts the others by their step numbers ("Moving x y, with 31 earlier steps (steps 0-30),
  leads to y being visited"), so that a long chain does not make a long summary.
- A step B with a D-link from step A *repairs* what A did: A's effect made B necessary.
  "Refilling the fridge repairs what serving coke did: there not being coke in the fridge."
  D-links from Init are no repairs (nothing was done), and a D-link is never followed
  further, so no claim chains through it.
"""

from __future__ import annotations

from collections.abc import Sequence

from aspexplain.explanation import GOAL, Explanation, LinkGroup, Sentence, StepExplanation
from aspexplain.task.model import Task
from aspexplain.words.chains import goal_facts_served
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import Words, join_phrases, sentence, step_ranges, steps_phrase

SUMMARY = "summary"
NAMED = 8  # at most this many steps serving a goal fact are named in its sentence


def _steps_subject(words: Words, steps: Sequence[int], numbered: bool = False) -> str:
    """Steps by their wording, numbered where one wording stands for several (or always)."""
    by_wording: dict[str, list[int]] = {}
    for step in steps:
        by_wording.setdefault(words.step(step), []).append(step)
    return join_phrases([f"{wording} ({steps_phrase(own)})" if numbered or len(own) > 1 else wording
                  for wording, own in by_wording.items()])


def _goal_sentences(words: Words, explanation: Explanation, task: Task) -> list[Sentence]:
    served = goal_facts_served(explanation)
    final: dict[str, list[LinkGroup]] = {}
    for group in explanation.link_groups:
        if group.kind == "E" and group.consumer == GOAL:
            final.setdefault(group.fact, []).append(group)
    by_steps: dict[tuple[int, ...], list[str]] = {}
    initially: list[str] = []
    for goal in (str(fact) for fact in task.goal):
        steps = tuple(step for step in range(len(task.steps)) if goal in served[step])
        if steps:
            by_steps.setdefault(steps, []).append(goal)
        elif any(group.init for group in final.get(goal, ())):
            initially.append(goal)
    sentences = []
    for steps, goals in by_steps.items():
        named = steps
        if len(steps) > NAMED:
            final_steps = {step for goal in goals for group in final.get(goal, ())
                           for step in group.steps}
            named = tuple(step for step in steps if step in final_steps)
        subject = _steps_subject(words, named)
        verb = "leads" if len({words.step(s) for s in named}) == 1 else "lead"
        kept = set(named)
        others = [step for step in steps if step not in kept]
        if others:
            runs = step_ranges(others)
            where = (steps_phrase(others) if len(runs) <= 3
                     else f"steps {others[0]} to {others[-1]}")
            noun = "step" if len(others) == 1 else "steps"
            subject = f"{subject}, with {len(others)} earlier {noun} ({where}),"
        text = sentence(f"{subject} {verb} to {join_phrases([words.fact(g) for g in goals])}")
        links = tuple(group for goal in goals for group in final.get(goal, ()))
        sentences.append(Sentence(text, links, words.referents(steps, goals, GOAL)))
    if initially:
        verb = "holds" if len(initially) == 1 else "hold"
        text = sentence(f"{join_phrases([words.fact(g) for g in initially])} {verb} initially")
        links = tuple(group for goal in initially for group in final[goal] if group.init)
        sentences.append(Sentence(text, links, words.referents((), initially, GOAL)))
    return sentences


def _repair_sentences(words: Words, explanation: Explanation) -> list[Sentence]:
    repairs: dict[tuple[int, tuple[int, ...]], list[LinkGroup]] = {}
    for group in explanation.link_groups:
        if group.kind == "D" and group.steps and group.consumer != GOAL:
            repairs.setdefault((int(group.consumer), tuple(group.steps)), []).append(group)
    sentences = []
    for (consumer, producers), groups in sorted(repairs.items()):
        repairer = words.step(consumer)
        same = repairer in {words.step(step) for step in producers}
        if same:
            repairer = f"{repairer} ({steps_phrase([consumer])})"
        facts = [group.fact for group in groups]
        text = sentence(f"{repairer} repairs what {_steps_subject(words, producers, same)} "
                         f"did: {join_phrases([words.fact(f) for f in facts])}")
        links = tuple(LinkGroup("D", g.fact, g.consumer, False, g.steps) for g in groups)
        sentences.append(Sentence(text, links, words.referents(producers, facts, consumer)))
    return sentences


def summarize(explanation: Explanation, task: Task, lexicon: Lexicon) -> StepExplanation:
    """The summary as one entry (action "summary"): the goal facts, then the repairs."""
    words = Words(task, lexicon)
    sentences = _goal_sentences(words, explanation, task) + _repair_sentences(words, explanation)
    text = " ".join(s.text for s in sentences) or "The goal holds initially: nothing to do."
    return StepExplanation(len(task.steps), SUMMARY, text, tuple(sentences))

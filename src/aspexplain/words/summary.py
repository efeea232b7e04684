"""A summary of the whole plan, made from E-links and D-links only (`explain --summary`).

The paper (Sect. IV-D) leaves open how to summarize a plan: chaining causal links gives false
transitive claims ("Serving coke achieves there being coke in the fridge", its (10)). This
project's answer:

- Step A *serves* goal fact g when a chain of E-links leads from A to (g, Goal)
  (`aspexplain.words.chains`). For each goal fact (every fact the goal reads, those of a
  quantified goal included), in the problem's order, one sentence names every step that
  serves it, the intermediate ones folded in: "Asking a human to open the lab door and moving
  from the office to the lab lead to being in the lab." All of them are needed there; when
  several steps each give the fact to the goal alone (overdetermination), the sentence says
  "either ... or": "Either serving coffee or serving water leads to having served a drink."
  Goal facts served by the same steps share a sentence; one that only Init gives "holds
  initially". When more than NAMED steps serve one, the sentence names the steps that give the
  fact to the goal and counts the others by their step numbers ("Moving x y, with 31 earlier
  steps (steps 0-30), leads to y being visited"), so that a long chain does not make a long
  summary.
- A step B with a D-link from step A *repairs* what A did: A's effect made B necessary.
  "Refilling the fridge repairs what serving coke did: there not being coke in the fridge."
  Only a producer that changed the fact counts (the fact did not hold before it): a step that
  re-asserts what already held did nothing to repair. D-links from Init are no repairs
  (nothing was done), and a D-link is never followed further, so no claim chains through it.
- No sentence is said twice. At `detail` "normal" (the default) the summary stays short enough
  to say: over MOST_SENTENCES sentences or MOST_WORDS words, the goal facts are grouped by
  predicate ("Steps 3-40 lead to 24 goal facts such as loc-x0-y1 being visited.") and the
  repairs counted in one sentence ("Steps 3, 6 and 7 repair what earlier steps did.": only
  that, when it is enough); "full" says everything, "brief" leaves out the repairs.
"""

from __future__ import annotations

from collections.abc import Sequence

from aspexplain.explanation import GOAL, Explanation, LinkGroup, Sentence, StepExplanation
from aspexplain.task.model import Atom, Task
from aspexplain.words.chains import goal_facts_served
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import (
    Words,
    counted,
    join_phrases,
    number,
    paragraph,
    sentence,
    step_ranges,
    steps_phrase,
)

SUMMARY = "summary"
NAMED = 8  # at most this many steps serving a goal fact are named in its sentence
# the default summary's bounds, past which it groups goal facts by predicate
MOST_SENTENCES = 8
MOST_WORDS = 150
NAMED_RUNS = 3  # runs of step numbers said; more are said by their count, first and last


def _steps_subject(words: Words, steps: Sequence[int], numbered: bool = False) -> str:
    """Steps by their wording, numbered where one wording stands for several (or always)."""
    by_wording: dict[str, list[int]] = {}
    for step in steps:
        by_wording.setdefault(words.step(step), []).append(step)
    return join_phrases([f"{wording} ({steps_phrase(own)})" if numbered or len(own) > 1
                         else wording for wording, own in by_wording.items()])


def _some_steps(steps: Sequence[int]) -> str:
    """"steps 0-3 and 7", or, past NAMED_RUNS runs, "40 steps from step 3 to step 1129"."""
    if len(step_ranges(steps)) <= NAMED_RUNS:
        return steps_phrase(steps)
    return f"{number(len(steps))} steps from step {steps[0]} to step {steps[-1]}"


def _final_groups(explanation: Explanation) -> dict[str, list[LinkGroup]]:
    """The E-groups to the goal by fact, in the goal's order: every fact the goal reads."""
    final: dict[str, list[LinkGroup]] = {}
    for group in explanation.link_groups:
        if group.kind == "E" and group.consumer == GOAL:
            final.setdefault(group.fact, []).append(group)
    return final


def _goal_facts(task: Task, final: dict[str, list[LinkGroup]]) -> list[str]:
    """The goal facts: those of the problem's goal in its order, then those that only a
    quantified or disjunctive goal reads (its support in the final state), as the links
    found them."""
    order = {str(fact): n for n, fact in enumerate(task.goal_literals())}
    return sorted(final, key=lambda fact: (order.get(fact, len(order)), fact))


def _goal_sentences(words: Words, explanation: Explanation, task: Task,
                    final: dict[str, list[LinkGroup]]) -> list[Sentence]:
    served = goal_facts_served(explanation)
    by_steps: dict[tuple[tuple[int, ...], tuple[int, ...]], list[str]] = {}
    initially: list[str] = []
    serving: dict[str, list[int]] = {}
    for step, its_goals in served.items():
        for goal in its_goals:
            serving.setdefault(goal, []).append(step)
    for goal in _goal_facts(task, final):
        steps = tuple(sorted(serving.get(goal, ())))
        givers = tuple(dict.fromkeys(step for group in final[goal] for step in group.steps))
        if steps:  # several givers each give the goal fact alone: "either ... or"
            by_steps.setdefault((steps, givers if len(givers) > 1 else ()), []).append(goal)
        elif any(group.init for group in final[goal]):
            initially.append(goal)
    sentences = []
    for (steps, either), goals in by_steps.items():
        facts = join_phrases([words.fact(g) for g in goals])
        links = tuple(group for goal in goals for group in final[goal])
        referents = words.referents(steps, goals, GOAL)
        if either:
            text = _either_sentence(words, steps, either, facts)
        else:
            text = _chain_sentence(words, steps, goals, final, facts)
        sentences.append(Sentence(text, links, referents))
    if initially:
        verb = "holds" if len(initially) == 1 else "hold"
        text = sentence(f"{join_phrases([words.fact(g) for g in initially])} {verb} initially")
        links = tuple(group for goal in initially for group in final[goal] if group.init)
        sentences.append(Sentence(text, links, words.referents((), initially, GOAL)))
    return sentences


def _chain_sentence(words: Words, steps: Sequence[int], goals: Sequence[str],
                    final: dict[str, list[LinkGroup]], facts: str) -> str:
    """"A, B and C lead to g": all of them are needed for it (one chain of E-links)."""
    named = tuple(steps)
    if len(steps) > NAMED:
        final_steps = {step for goal in goals for group in final[goal] for step in group.steps}
        named = tuple(step for step in steps if step in final_steps)
    subject = _steps_subject(words, named)
    verb = "leads" if len({words.step(s) for s in named}) == 1 else "lead"
    kept = set(named)
    others = [step for step in steps if step not in kept]
    if others:
        runs = step_ranges(others)
        where = (steps_phrase(others) if len(runs) <= NAMED_RUNS
                 else f"steps {others[0]} to {others[-1]}")
        noun = "step" if len(others) == 1 else "steps"
        subject = f"{subject}, with {len(others)} earlier {noun} ({where}),"
    return sentence(f"{subject} {verb} to {facts}")


def _either_sentence(words: Words, steps: Sequence[int], givers: Sequence[int],
                     facts: str) -> str:
    """"Either A or B leads to g": each of the givers alone gives g to the goal (the paper's
    overdetermination); the steps that serve it through them are counted."""
    named = [f"{words.step(j)} (step {j})" for j in givers] if len(
        {words.step(j) for j in givers}) < len(givers) else [words.step(j) for j in givers]
    if len(named) > NAMED_RUNS:
        more = f"{len(named) - NAMED_RUNS} more"
        subject = f"any of {join_phrases([*named[:NAMED_RUNS], more])}"
    else:
        subject = "either " + " or ".join(named)
    others = [step for step in steps if step not in set(givers)]
    after = f", with {counted(len(others), 'earlier step')} ({_some_steps(others)})," if (
        others) else ""
    return sentence(f"{subject}{after} leads to {facts}")


def _changed(task: Task, queries: set[tuple[Atom, int]]) -> set[tuple[Atom, int]]:
    """Of the (atom, step) queries, those where the atom did not hold before the step: one
    run of the plan, reading only the states asked about."""
    by_step: dict[int, list[Atom]] = {}
    for atom, index in queries:
        by_step.setdefault(index, []).append(atom)
    found = set()
    state = task.init
    for step in task.steps:
        for atom in by_step.get(step.index, ()):
            if atom not in state:
                found.add((atom, step.index))
        state = step.apply(state)
    return found


def _repair_sentences(words: Words, explanation: Explanation, task: Task) -> list[Sentence]:
    """B repairs what A did when A's fact demands B and A changed that fact (it did not hold
    before A: a step that re-asserts it, or Init, did nothing to repair)."""
    groups = [g for g in explanation.link_groups
              if g.kind == "D" and g.steps and g.consumer != GOAL]
    queries = {(words.facts[g.fact].atom, step) for g in groups for step in g.steps}
    negated = {(words.facts[g.fact].atom, step) for g in groups for step in g.steps
               if not words.facts[g.fact].positive}
    absent = _changed(task, queries)

    def changed(fact: str, step: int) -> bool:
        """Whether step made `fact` true where it was not: a positive fact absent before the
        step, a negated one present before it."""
        key = (words.facts[fact].atom, step)
        return (key in absent) != (key in negated)

    repairs: dict[tuple[int, tuple[int, ...]], list[LinkGroup]] = {}
    for group in groups:
        producers = tuple(step for step in group.steps if changed(group.fact, step))
        if producers:
            repairs.setdefault((int(group.consumer), producers), []).append(
                LinkGroup("D", group.fact, group.consumer, False, producers))
    sentences = []
    for (consumer, producers), kept in sorted(repairs.items()):
        repairer = words.step(consumer)
        same = repairer in {words.step(step) for step in producers}
        if same:
            repairer = f"{repairer} ({steps_phrase([consumer])})"
        facts = [group.fact for group in kept]
        text = sentence(f"{repairer} repairs what {_steps_subject(words, producers, same)} "
                        f"did: {join_phrases([words.fact(f) for f in facts])}")
        sentences.append(Sentence(text, tuple(kept), words.referents(producers, facts,
                                                                      consumer)))
    return sentences


def _grouped_sentences(words: Words, explanation: Explanation, task: Task,
                       final: dict[str, list[LinkGroup]]) -> list[Sentence]:
    """The goal facts grouped by predicate, one sentence each: "Steps 3-40 lead to 24 goal
    facts such as loc-x0-y1 being visited." (the bounded summary)."""
    served = goal_facts_served(explanation)
    by_predicate: dict[tuple[str, bool], list[str]] = {}
    for goal in _goal_facts(task, final):
        fact = words.facts[goal]
        by_predicate.setdefault((fact.atom.predicate, fact.positive), []).append(goal)
    sentences = []
    for goals in by_predicate.values():
        steps = sorted({step for step, served_goals in served.items()
                        if not served_goals.isdisjoint(goals)})
        links = tuple(group for goal in goals for group in final[goal])
        example = words.fact(goals[0])
        facts = join_phrases([words.fact(g) for g in goals]) if len(goals) <= 2 else (
            f"{counted(len(goals), 'goal fact')} such as {example}")
        if steps:  # a few steps by their actions, more by their numbers
            subject = (_steps_subject(words, steps) if len(steps) <= NAMED_RUNS
                       else _some_steps(steps))
            verb = "leads" if len(steps) == 1 else "lead"
            text = sentence(f"{subject} {verb} to {facts}")
        else:
            text = sentence(f"{facts} {'holds' if len(goals) == 1 else 'hold'} initially")
        sentences.append(Sentence(text, links, words.referents((), goals[:1], GOAL)))
    if len(sentences) > MOST_SENTENCES - 1:  # the rest of the goal in one sentence
        rest = sentences[MOST_SENTENCES - 2:]
        count = sum(len(group) for group in list(by_predicate.values())[MOST_SENTENCES - 2:])
        text = sentence(f"other steps lead to {counted(count, 'more goal fact')}")
        sentences = [*sentences[:MOST_SENTENCES - 2],
                     Sentence(text, tuple(link for s in rest for link in s.links), ())]
    return sentences


def _counted_repairs(repairs: Sequence[Sentence]) -> list[Sentence]:
    """The repairs as one sentence: "Steps 5, 8 and 12 repair what earlier steps did."."""
    if not repairs:
        return []
    steps = sorted({int(group.consumer) for s in repairs for group in s.links
                    if isinstance(group, LinkGroup)})
    verb = "repairs" if len(steps) == 1 else "repair"
    text = sentence(f"{_some_steps(steps)} {verb} what earlier steps did")
    return [Sentence(text, tuple(link for s in repairs for link in s.links), ())]


def _words_in(sentences: Sequence[Sentence]) -> int:
    return sum(len(s.text.split()) for s in sentences)


def summarize(explanation: Explanation, task: Task, lexicon: Lexicon,
              detail: str = "normal") -> StepExplanation:
    """The summary as one entry (action "summary"): the goal facts, then the repairs (not
    at `detail` "brief"); each sentence once, and bounded unless `detail` is "full"."""
    words = Words(task, lexicon)
    final = _final_groups(explanation)
    goals = _goal_sentences(words, explanation, task, final)
    repairs = [] if detail == "brief" else _repair_sentences(words, explanation, task)
    said = list(paragraph(len(task.steps), SUMMARY, [*goals, *repairs]).sentences)

    def too_long(sentences: list[Sentence]) -> bool:
        return len(sentences) > MOST_SENTENCES or _words_in(sentences) > MOST_WORDS

    if detail != "full" and too_long(said):  # the repairs counted, then goal facts grouped
        said = list(paragraph(len(task.steps), SUMMARY,
                              [*goals, *_counted_repairs(repairs)]).sentences)
        if too_long(said):
            grouped = _grouped_sentences(words, explanation, task, final)
            said = list(paragraph(len(task.steps), SUMMARY,
                                  [*grouped, *_counted_repairs(repairs)]).sentences)
    text = " ".join(s.text for s in said) or "The goal holds initially: nothing to do."
    return StepExplanation(len(task.steps), SUMMARY, text, tuple(said))

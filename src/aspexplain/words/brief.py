"""`--detail brief`: each step in one sentence, what a robot says before it executes the step.

PlanVerb's "specificity" axis at its low end. The sentence gives the step's strongest reason,
the facts of its D-links (what made it necessary), and what it is for, the goal facts its
chains of E-links serve (chains.py): "Asking a human to close the lab door is needed because
of the office not being sound-protected, and leads to the office being sound-protected." At
most NAMED facts of each are named, the rest counted. A step with neither says what it
enables; a superfluous step says that it is not needed. Facts no step changes are left out
unless `static` keeps them, as in the normal paragraphs.
"""

from __future__ import annotations

from collections.abc import Sequence

from aspexplain.explanation import GOAL, Explanation, LinkGroup, Sentence, StepExplanation
from aspexplain.task.model import Task
from aspexplain.words.chains import goal_facts_served
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import (
    NOTHING,
    NOTHING_DECIDED,
    GroupIndex,
    Words,
    counted,
    join_phrases,
    paragraph,
    sentence,
    undecided_sentences,
)

NAMED = 3  # facts named in a brief sentence; the others are counted


def _named(phrases: Sequence[str], noun: str) -> str:
    """"a, b and c", or "a, b, c and 4 more facts"."""
    if len(phrases) <= NAMED:
        return join_phrases(phrases)
    rest = len(phrases) - NAMED
    return f"{', '.join(phrases[:NAMED])} and {counted(rest, 'more ' + noun)}"


def _because(phrases: Sequence[str]) -> str:
    """"because of a and b"; a lexicon's "that" clauses read "because coke is not served"
    (all of them) or "because of the fact that ..." (among gerund phrases)."""
    if all(phrase.startswith("that ") for phrase in phrases):
        return f"because {_named([phrase[5:] for phrase in phrases], 'fact')}"
    return "because of " + _named([f"the fact {phrase}" if phrase.startswith("that ") else phrase
                                   for phrase in phrases], "fact")


def brief_explanations(explanation: Explanation, task: Task, lexicon: Lexicon,
                       static: bool = False) -> list[StepExplanation]:
    """One sentence per step (and the goal facts Init alone fulfills, if any)."""
    words = Words(task, lexicon)
    index = GroupIndex(explanation.link_groups)
    served = goal_facts_served(explanation)
    goal_order = {str(fact): n for n, fact in enumerate(task.goal_literals())}
    superfluous = set(explanation.superfluous_steps)
    undecided = undecided_sentences(explanation, words)
    cut = bool(explanation.undecided or explanation.unexamined_steps)

    def brief(step: int) -> list[Sentence]:
        action = words.step(step)
        d_groups = sorted((g for g in index.consumed(step) if g.kind == "D"),
                          key=lambda g: (not g.init, g.steps[0] if g.steps else -1, g.fact))
        made = [str(fact) for fact in task.made(step)]
        e_out = index.e_produced(step, made)
        links: tuple[LinkGroup, ...] = (*d_groups, *e_out)
        reasons = list(dict.fromkeys(g.fact for g in d_groups if static or not g.static))
        goals = sorted(served[step], key=lambda fact: (goal_order.get(fact, len(goal_order)),
                                                        fact))
        if step in superfluous:
            text = f"{action} is not needed: the plan reaches the goal without it"
        elif reasons and goals:
            text = (f"{action} is needed {_because([words.fact(f) for f in reasons])}, and "
                    f"leads to {_named([words.fact(f) for f in goals], 'goal fact')}")
        elif reasons:
            text = f"{action} is needed {_because([words.fact(f) for f in reasons])}"
        elif goals:
            text = f"{action} leads to {_named([words.fact(f) for f in goals], 'goal fact')}"
        else:
            consumers = list(dict.fromkeys(g.consumer for g in e_out))
            if not consumers:
                return [undecided[step]] if step in undecided else []
            text = f"{action} enables {_named([words.consumer(c) for c in consumers], 'step')}"
        facts = [*reasons, *goals]
        said = [Sentence(sentence(text), links, words.referents((step,), facts, GOAL))]
        return [*said, undecided[step]] if step in undecided else said

    nothing = NOTHING_DECIDED if cut else NOTHING
    result = [paragraph(step.index, str(step), brief(step.index), nothing)
              for step in task.steps]
    initially = [g for g in index.consumed(GOAL) if g.init]  # the goal's, static or not
    if initially:
        facts = [words.fact(g.fact) for g in initially]
        verb = "holds" if len(facts) == 1 else "hold"
        text = sentence(f"{_named(facts, 'fact')} {verb} initially and fulfill"
                        f"{'s' if len(facts) == 1 else ''} the goal")
        result.append(paragraph(len(task.steps), "goal", [
            Sentence(text, tuple(initially),
                     words.referents((), [g.fact for g in initially], GOAL))]))
    return result

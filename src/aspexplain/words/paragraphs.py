"""The paragraphs of an explanation, whatever the plan's semantics: the one place that picks
the temporal wording (temporal.py, design-temporal.md 6) or the sequential one (verbalize.py,
and brief.py for `--detail brief`)."""

from __future__ import annotations

from aspexplain.explanation import Explanation, StepExplanation
from aspexplain.task.model import Task
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import causal_explanations, explanations


def step_explanations(explanation: Explanation, task: Task, lexicon: Lexicon,
                      order: str = "d-first", detail: str = "normal",
                      static: bool = False) -> list[StepExplanation]:
    """One paragraph per step (and one for the goal when Init alone fulfills part of it), D-
    links first or, with `order` "e-first", E-links first; `detail` and `static` as
    verbalize.explanations has them. `detail` brief is one sentence a step for any plan: it
    names facts and goal facts, never snaps. Otherwise a temporal plan is worded in full,
    with every fact (the command line refuses `static` for one)."""
    if detail == "brief":
        # imported here, as below: the default detail's start-up does not load it
        from aspexplain.words.brief import brief_explanations

        return brief_explanations(explanation, task, lexicon, static)
    if task.temporal:
        # imported here, as below: a sequential plan's start-up does not load them
        from aspexplain.words.temporal import temporal_explanations

        return temporal_explanations(explanation, task, lexicon, order)
    return explanations(explanation, task, lexicon, order, detail, static)


def step_causal_explanations(explanation: Explanation, task: Task,
                             lexicon: Lexicon) -> list[StepExplanation]:
    """The causal links read as intended, one paragraph per step."""
    if task.temporal:
        from aspexplain.words.temporal import temporal_causal_explanations

        return temporal_causal_explanations(explanation, task, lexicon)
    return causal_explanations(explanation, task, lexicon)

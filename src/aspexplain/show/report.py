"""The HTML report (`aspexplain report`): one self-contained file to open in a browser.

The plan is a timeline (`timeline.py`'s arc diagram) with each step's paragraph below it;
clicking or hovering a step highlights its links and shows its paragraph, and a filter shows
D-, E- and causal links. The page is made from the package's templates (`templates/`: the
page, one step's section, the style and the script); this module only fills their `{{slot}}`s
with escaped text and the drawing. Nothing is loaded from anywhere: the style and the script
are inlined, and the page's content security policy forbids any other load.

What other parts of aspexplain say about a plan drops in through `ReportExtras`: a summary of
the plan, sentences about a step (such as the counterfactual witnesses of its D-links), and a
sentence about one link (shown in its tooltip). Without them, their slots stay hidden.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from functools import cache
from html import escape
from importlib import resources
from types import MappingProxyType
from typing import NamedTuple

from aspexplain.explanation import GOAL, Consumer, Explanation, Producer, StepExplanation
from aspexplain.show.pictures import Phrases, causal_arcs, link_arcs, link_count
from aspexplain.show.render import undecided_text
from aspexplain.show.timeline import timeline_svg
from aspexplain.words.verbalize import steps_phrase

_SLOT = re.compile(r"\{\{(\w+)\}\}")
_COMMENT = re.compile(r"<!--.*?-->\n?", re.DOTALL)
_HIDDEN = " hidden"

LinkKey = tuple[str, Producer, str, Consumer]  # kind, producer, fact (PDDL), consumer


class ReportExtras(NamedTuple):
    """What the report shows beside the links and paragraphs, when it is known.

    `summary`: an account of the whole plan, shown above the timeline. `step_notes`: more
    sentences about a step, by step number (the goal is `len(plan)`), listed under its
    paragraph. `link_notes`: a sentence about one link, by (kind, producer, fact, consumer)
    as in `Link`, added to the link's tooltip and to the step's list of links.
    """

    summary: str | None = None
    step_notes: Mapping[int, Sequence[str]] = MappingProxyType({})
    link_notes: Mapping[LinkKey, str] = MappingProxyType({})


@cache
def _template(name: str) -> str:
    """A template's text; an HTML template's comments, which are for its readers, dropped."""
    text = resources.files("aspexplain.show").joinpath("templates", name).read_text(
        encoding="utf-8")
    return _COMMENT.sub("", text) if name.endswith(".html") else text


def _fill(template: str, slots: Mapping[str, str]) -> str:
    """Each `{{name}}` replaced by its value, which is not scanned again."""
    return _SLOT.sub(lambda match: slots[match[1]], template)


def _hidden(shown: object) -> str:
    return "" if shown else _HIDDEN


def _by_step(entries: Sequence[StepExplanation]) -> dict[int, str]:
    return {entry.step: entry.text for entry in entries}


def _sections(explanation: Explanation, extras: ReportExtras) -> str:
    """One section per step, and one for the goal when something is said of it (the facts
    that Init alone fulfills, or a note)."""
    step_template = _template("step.html")
    texts = _by_step(explanation.explanations)
    causal = _by_step(explanation.causal_explanations)
    superfluous = set(explanation.superfluous_steps)
    goal = len(explanation.plan)
    shown = list(range(goal))
    if goal in texts or goal in causal or goal in extras.step_notes:
        shown.append(goal)
    sections = []
    for step in shown:
        notes = extras.step_notes.get(step, ())
        sections.append(_fill(step_template, {
            "classes": " superfluous" if step in superfluous else "",
            "node": GOAL if step == goal else str(step),
            "number": "Goal" if step == goal else str(step),
            "action": "" if step == goal else escape(explanation.plan[step]),
            "superfluous_hidden": _hidden(step in superfluous),
            "text": escape(texts.get(step, "")),
            "causal": escape(causal.get(step, "")),
            "causal_hidden": _hidden(step in causal),
            "notes": "".join(f"<li>{escape(note)}</li>" for note in notes),
            "notes_hidden": _hidden(notes),
        }))
    return "".join(sections)


def _overview(explanation: Explanation, causal_count: int) -> str:
    steps = len(explanation.plan)
    d_links = sum(len(g.producers) for g in explanation.link_groups if g.kind == "D")
    e_links = link_count(explanation) - d_links
    parts = [f"{steps} step{'s' if steps != 1 else ''}", f"{d_links:,} D-links",
             f"{e_links:,} E-links", f"{causal_count:,} causal links"]
    superfluous = explanation.superfluous_steps
    said = " \N{MIDDLE DOT} ".join(parts) + ". "
    if superfluous:
        said += (f"Superfluous ({steps_phrase(superfluous)}): some valid subsequence of the plan "
                 "leaves them out, so their links may not read as intended.")
    else:
        said += "No step is superfluous."
    return escape(said)


def to_html(explanation: Explanation, phrase: Phrases, title: str,
            extras: ReportExtras | None = None) -> str:
    """The report's page for `explanation`, its facts worded by `phrase` (see
    `pictures.fact_phrases`), under `title`."""
    extras = extras or ReportExtras()
    arcs, condensed = link_arcs(explanation, phrase)
    causal = causal_arcs(explanation, phrase)
    notice = ""
    if condensed:
        notice = (f"This plan has {link_count(explanation):,} links, too many to draw one by "
                  "one: the links of one fact to one consumer are one arc, from the nearest "
                  "producer, and its tooltip says how many producers it stands for.")
    undecided = undecided_text(explanation).strip("\n")
    return _fill(_template("report.html"), {
        "title": escape(title),
        "style": _template("report.css"),
        "script": _template("report.js"),
        "overview": _overview(explanation, len(causal)),
        "notice": escape(notice),
        "notice_hidden": _hidden(notice),
        "undecided": escape(undecided),
        "undecided_hidden": _hidden(undecided),
        "summary": escape(extras.summary or ""),
        "summary_hidden": _hidden(extras.summary),
        "timeline": timeline_svg(explanation.plan, explanation.superfluous_steps,
                                 [*arcs, *causal], extras.link_notes),
        "steps": _sections(explanation, extras),
    })

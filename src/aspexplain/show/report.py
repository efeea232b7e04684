"""The HTML report (`aspexplain report`): one self-contained file to open in a browser.

The plan is a timeline (`timeline.py`'s arc diagram; a temporal plan's is `gantt.py`'s Gantt
chart, its steps as bars on a time axis) with each step's paragraph below it;
clicking or hovering a step highlights its links and shows its paragraph, and a filter shows
D-, E- and causal links. A search box finds a step by its number or its action's words; a long
summary is collapsed to its first lines; a plan wider than the window gets an overview of the
whole plan (a zoomable strip to move the timeline with). On a plan of more than `LAZY_LINKS`
links the script draws only the links of the steps in view and of the selected step, and the
browser lays out only the paragraphs in view, so the page is ready before it has drawn the
whole plan. The page is made from the package's templates (`templates/`: the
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
from aspexplain.show.gantt import gantt_svg
from aspexplain.show.pictures import Phrases, causal_arcs, link_arcs, link_count
from aspexplain.show.render import undecided_text
from aspexplain.show.timeline import data_script, timeline_svg
from aspexplain.words.verbalize import steps_phrase

_SLOT = re.compile(r"\{\{(\w+)\}\}")
_COMMENT = re.compile(r"<!--.*?-->\n?", re.DOTALL)
_HIDDEN = " hidden"
# past this many links (E, D and causal), the report's script draws only those of the steps in
# view and of the selected step, from a template (timeline.drawing); below it, all are drawn
LAZY_LINKS = 1500
# a longer summary is shown collapsed to its first sentences (up to about this many
# characters), with a button to show it all; the rest is not laid out until then
SUMMARY_SHOWN = 320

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


def _sections(explanation: Explanation, extras: ReportExtras, lazy: bool) -> str:
    """One section per step, and one for the goal when something is said of it (the facts
    that Init alone fulfills, or a note). `lazy`: as data (`timeline.data_script`), a list of
    each section's markup, for the report's script to put into the page a few at a time once
    the page is shown."""
    step_template = _template("step.html")
    texts = _by_step(explanation.explanations)
    causal = _by_step(explanation.causal_explanations)
    superfluous = set(explanation.superfluous_steps)
    goal = len(explanation.plan)
    shown = list(range(goal))
    if goal in texts or goal in causal or goal in extras.step_notes:
        shown.append(goal)
    when = {entry.step: (f" at {entry.start}" if entry.start == entry.end
                         else f" {entry.start}\N{EN DASH}{entry.end}")
            for entry in explanation.schedule}
    sections = []
    for step in shown:
        notes = extras.step_notes.get(step, ())
        sections.append(_fill(step_template, {
            "classes": " superfluous" if step in superfluous else "",
            "node": GOAL if step == goal else str(step),
            "number": "Goal" if step == goal else str(step),
            "action": "" if step == goal else escape(explanation.plan[step]
                                                     + when.get(step, "")),
            "superfluous_hidden": _hidden(step in superfluous),
            "text": escape(texts.get(step, "")),
            "causal": escape(causal.get(step, "")),
            "causal_hidden": _hidden(step in causal),
            "notes": "".join(f"<li>{escape(note)}</li>" for note in notes),
            "notes_hidden": _hidden(notes),
        }))
    if lazy:
        return data_script("all-steps", [section.strip("\n") for section in sections])
    return "".join(sections)


def _summary(summary: str) -> str:
    """The summary's markup: all of it, or (a long one) its first sentences, an ellipsis and
    the rest hidden, for the button to show."""
    if len(summary) <= SUMMARY_SHOWN:
        return escape(summary)
    cut = summary.rfind(". ", 0, SUMMARY_SHOWN) + 1 or summary.rfind(" ", 0, SUMMARY_SHOWN)
    if cut <= 0:
        cut = SUMMARY_SHOWN
    return (f'{escape(summary[:cut])}<span class="ellipsis"> \N{HORIZONTAL ELLIPSIS}</span>'
            f'<span class="rest" hidden>{escape(summary[cut:])}</span>')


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
    drawn = [*arcs, *causal]
    lazy = len(drawn) > LAZY_LINKS
    summary = extras.summary or ""
    return _fill(_template("report.html"), {
        "title": escape(title),
        "style": _template("report.css"),
        "script": _template("report.js"),
        "overview": _overview(explanation, len(causal)),
        "notice": escape(notice),
        "notice_hidden": _hidden(notice),
        "undecided": escape(undecided),
        "undecided_hidden": _hidden(undecided),
        "summary": _summary(summary),
        "summary_hidden": _hidden(summary),
        "summary_class": ' class="collapsed"' if len(summary) > SUMMARY_SHOWN else "",
        "more_hidden": _hidden(len(summary) > SUMMARY_SHOWN),
        "summary_words": f"{len(summary.split()):,}",
        "timeline": (gantt_svg(explanation.plan, explanation.schedule,
                               explanation.superfluous_steps, drawn, extras.link_notes,
                               lazy_links=lazy) if explanation.schedule else
                     timeline_svg(explanation.plan, explanation.superfluous_steps,
                                  drawn, extras.link_notes, lazy_links=lazy)),
        "steps": _sections(explanation, extras, lazy),
    })

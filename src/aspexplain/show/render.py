"""Render an explanation for people (text) and programs (JSON, plan-explainer's JSON)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from aspexplain.explanation import GOAL, INIT, Explanation, Link, StepExplanation
from aspexplain.words.verbalize import DASH


def to_text(entries: Sequence[StepExplanation]) -> str:
    """One paragraph per step, opened by the step's number and action (or "Goal", "Summary")."""
    paragraphs = []
    for entry in entries:
        heading = ("Goal" if entry.action == "goal" else "Summary" if entry.action == "summary"
                   else f"{entry.step} {entry.action}" + (f" {entry.when}" if entry.when else ""))
        paragraphs.append(f"{heading}\n{entry.text}\n")
    return "\n".join(paragraphs)


def undecided_text(explanation: Explanation) -> str:
    """What a time limit left open, after the explanations."""
    if explanation.complete:
        return ""
    lines = ["", "Undecided (the time limit was reached):"]
    lines += [f"  does {d.fact} demand step {d.step} {explanation.plan[d.step]}?"
              for d in explanation.undecided]
    lines += [f"  every fact before step {t} {explanation.plan[t]}"
              for t in explanation.unexamined_steps]
    lines += [f"  is step {t} {explanation.plan[t]} superfluous?"
              for t in explanation.undecided_steps]
    return "\n".join(lines) + "\n"


def _dump(data: dict[str, Any]) -> str:
    from aspexplain.show import jsontext  # json's import is paid only for JSON output

    return jsontext.dumps(data)


def _stream(data: dict[str, Any], write: Callable[[str], None]) -> None:
    from aspexplain.show import jsontext

    jsontext.write(data, write)


def to_json(explanation: Explanation, entries: Sequence[StepExplanation],
            summary: StepExplanation | None = None) -> str:
    return _dump(json_stream(explanation, entries, summary))


def write_json(explanation: Explanation, entries: Sequence[StepExplanation],
               summary: StepExplanation | None, write: Callable[[str], None]) -> None:
    """The text of to_json, handed to `write` in pieces as it is made: the links are made
    one at a time from the link groups, so memory stays that of the groups, however many
    links they spell out."""
    _stream(json_stream(explanation, entries, summary), write)


def json_stream(explanation: Explanation, entries: Sequence[StepExplanation],
                 summary: StepExplanation | None = None) -> dict[str, Any]:
    """What to_json prints, as a dict whose links and explanations are iterators
    (`Explanation.json_stream`), for jsontext to write once; `explain --why` adds the
    witnesses to it."""
    data = explanation.json_stream()
    data["explanations"] = (entry.json_stream() for entry in entries)
    if summary is not None:
        data["summary"] = summary.json_stream()
    return data


def to_plan_explainer(explanation: Explanation, entries: Sequence[StepExplanation]) -> str:
    """The JSON of the paper's own tool (existenzquantor/plan-explainer), names in lower case.

    That tool has no time limit, so its format cannot say that something was left open; when
    `--timeout` cut the search short, an "UNDECIDED" key (as our JSON's "undecided") is added,
    since otherwise the missing links would read as decided absences.
    """
    return _dump(plan_explainer_stream(explanation, entries))


def write_plan_explainer(explanation: Explanation, entries: Sequence[StepExplanation],
                         write: Callable[[str], None]) -> None:
    """The text of to_plan_explainer, handed to `write` in pieces as it is made."""
    _stream(plan_explainer_stream(explanation, entries), write)


def plan_explainer_stream(explanation: Explanation,
                          entries: Sequence[StepExplanation]) -> dict[str, Any]:
    """to_plan_explainer's data, its links as iterators for jsontext to write once."""
    goal_step = len(explanation.plan)

    def row(link: Link) -> list[Any]:
        if link.producer == INIT:
            producer: list[Any] = [-1, "Init"]
        else:
            producer = [link.producer, explanation.plan[int(link.producer)].lower()]
        if link.consumer == GOAL:
            consumer: list[Any] = [goal_step, "Goal"]
        else:
            consumer = [link.consumer, explanation.plan[int(link.consumer)].lower()]
        return [*producer, link.fact.lower(), *consumer]

    data: dict[str, Any] = {
        # two passes over the links made one at a time, not `d_links` and `e_links`
        "D-LINKS": (row(link) for link in explanation.iter_links() if link.kind == "D"),
        "E-LINKS": (row(link) for link in explanation.iter_links() if link.kind == "E"),
        "VERBALIZATION": {f"ACTION{e.step}": e.text for e in entries if e.action != "goal"},
    }
    if not explanation.complete:
        data["UNDECIDED"] = {
            "facts": [{"fact": d.fact.lower(), "step": d.step} for d in explanation.undecided],
            "steps": list(explanation.unexamined_steps),
            "superfluous": list(explanation.undecided_steps),
        }
    return data


def superfluous_warnings(explanation: Explanation) -> list[str]:
    """One warning line naming the superfluous steps, if there are any.

    Consecutive steps of one action are one range ("0-1998 (toggle)", with an en dash), so
    the line stays short when a plan repeats a step many times.
    """
    steps = explanation.superfluous_steps
    if not steps:
        return []
    runs: list[tuple[int, int]] = []
    for step in steps:
        if runs and step == runs[-1][1] + 1 and explanation.plan[step] == explanation.plan[
                runs[-1][1]]:
            runs[-1] = (runs[-1][0], step)
        else:
            runs.append((step, step))
    named = ", ".join(f"{a} {explanation.plan[a]}" if a == b else f"{a}{DASH}{b} "
                      f"{explanation.plan[a]}" for a, b in runs)
    return [f"warning: {len(steps)} superfluous step(s), each left out by some valid subsequence "
            f"of the plan, so their links may not read as intended: {named}"]

"""The words of `aspexplain whynot` (planning/contrast.py computes the answers): one paragraph for
the verdict, in the lexicon's words, then the contrast plan and, for "instead", what B would
have been for in it: its D- and E-links as `aspexplain why` gives them (words/why.py)."""

from __future__ import annotations

from typing import Any, NamedTuple

from aspexplain.planning.contrast import (
    INIT,
    INSTEAD,
    INVALID,
    NO_PLAN,
    NOT_APPLICABLE,
    PLAN,
    SKIP,
    VALID,
    WITHOUT,
    Contrast,
)
from aspexplain.planning.planner import shown_cost
from aspexplain.task.model import Fact, Step, Task
from aspexplain.words.lexicon import Lexicon
from aspexplain.words.verbalize import join_phrases, sentence
from aspexplain.words.why import Answer, answer_text


class WhyNot(NamedTuple):
    """The answer to a contrastive question: the verdict (`contrast`), its paragraph
    (`text`), and for a contrast plan of "instead", `why` of B in that plan (`b_answer`)."""

    contrast: Contrast
    text: str
    b_answer: Answer | None = None

    @property
    def verdict(self) -> str:
        return self.contrast.verdict

    def to_json(self) -> dict[str, Any]:
        data = self.contrast.to_json()
        data["text"] = self.text
        data["explanation"] = None if self.b_answer is None else self.b_answer.to_json()
        return data

    def to_text(self) -> str:
        """`aspexplain whynot` as text."""
        found = self.contrast
        lines = [_question(found), self.text]
        if found.contrast is not None and found.verdict in (PLAN, VALID):
            lines += ["", "The contrast plan:"]
            lines += [f"  {j} {action}" for j, action in enumerate(found.contrast)] or [
                "  (the empty plan)"]
        if self.b_answer is not None:
            lines += ["", f"What {found.action} is for in the contrast plan:",
                      answer_text(self.b_answer, found.contrast or ()).rstrip("\n")]
        return "\n".join(lines) + "\n"


def _question(found: Contrast) -> str:
    if found.question == INSTEAD:
        return (f"Why not {found.action} instead of step {found.step} "
                f"{found.given[found.step or 0]}?")
    if found.question == WITHOUT:
        return f"Why not a plan without {found.action}?"
    return f"Why not the plan without step {found.step} {found.action}?"


def _facts(task: Task, action: Step | None) -> dict[str, Fact]:
    atoms = [*task.atoms, *((f.atom for f in action.literals()) if action else ())]
    return {str(Fact(a, p)): Fact(a, p) for a in atoms for p in (True, False)}


def _steps(count: int) -> str:
    return f"{count} step" if count == 1 else f"{count} steps"


def verdict_text(found: Contrast, task: Task, lexicon: Lexicon, action: Step | None) -> str:
    """The verdict's paragraph, in the lexicon's words."""
    facts = _facts(task, action)

    def fact(text: str) -> str:
        return lexicon.fact(facts[text]) if text in facts else text

    doing = lexicon.action(action) if action is not None else found.action
    given = len(found.given)
    if found.verdict == NOT_APPLICABLE:
        reasons = []
        for unmet in found.unmet:
            negated = facts[unmet.fact].negated() if unmet.fact in facts else None
            if unmet.made_by == INIT and negated is not None:
                reasons.append(f"{fact(str(negated))} holds initially")
            elif isinstance(unmet.made_by, int) and negated is not None:
                reasons.append(f"{lexicon.action(task.steps[unmet.made_by])} (step "
                               f"{unmet.made_by}) results in {fact(str(negated))}")
            else:
                reasons.append(f"{fact(unmet.fact)} does not hold")
        needs = join_phrases([fact(u.fact) for u in found.unmet])
        return sentence(f"{doing} cannot be done at step {found.step}: it needs {needs}, but "
                        + join_phrases(reasons))
    if found.verdict == NO_PLAN:
        where = f"at step {found.step}" if found.question == INSTEAD else "never"
        bound = (f"no plan of at most {_steps(found.max_steps)} in all reaches the goal"
                 if not found.unsolvable else "no plan of any length reaches the goal")
        text = (f"{doing} can be done {where}, but then {bound}" if found.question == INSTEAD
                else f"Without {doing}, {bound}")
        text = sentence(text)
        if found.out_of_reach:
            text += " " + sentence(("Out of reach whatever is done: " if found.unsolvable
                                    else "Out of reach within that bound: ")
                                   + join_phrases([fact(f) for f in found.out_of_reach]))
        else:
            text += " Each goal fact can be reached on its own within that bound, but not all."
        return text
    if found.verdict in (PLAN, VALID):
        count = len(found.contrast or ())
        cost = count if found.contrast_cost is None else found.contrast_cost
        if found.question == INSTEAD:
            lead = (f"{doing} at step {found.step} leads to a plan of {_steps(count)} (cost "
                    f"{shown_cost(cost)}{', the cheapest that does so' if found.costed else ''})")
        elif found.question == WITHOUT:
            lead = (f"The {'cheapest' if found.costed else 'shortest'} plan without {doing} "
                    f"has {_steps(count)} (cost {shown_cost(cost)})")
        else:
            lead = (f"Without step {found.step}, the plan of {_steps(count)} is still valid "
                    f"(cost {shown_cost(cost)})")
        text = sentence(f"{lead}, against the given plan's {_steps(given)} "
                        f"(cost {shown_cost(found.given_cost)})")
        if not found.proven:
            text += (f" It is the cheapest of at most {_steps(found.max_steps)} in all, not "
                     "proven the cheapest: a longer plan might cost less.")
        if found.question != SKIP and found.first_difference is not None:
            text += f" They differ first at step {found.first_difference}."
        return text
    if found.verdict == INVALID:
        return sentence(f"Without step {found.step}, the plan is not valid: {found.message}")
    return "The time limit was reached before the question was answered."

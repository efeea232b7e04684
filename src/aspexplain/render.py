"""Render an explanation for people (text) and programs (JSON)."""

from __future__ import annotations

import json

from aspexplain.explanation import GOAL, INIT, Consumer, Explanation, Producer


def _producer(producer: Producer, plan: tuple[str, ...]) -> str:
    return "Init" if producer == INIT else f"{producer} {plan[int(producer)]}"


def _consumer(consumer: Consumer, plan: tuple[str, ...]) -> str:
    return "Goal" if consumer == GOAL else f"{consumer} {plan[int(consumer)]}"


def to_text(explanation: Explanation) -> str:
    plan = explanation.plan
    lines = [f"Plan ({len(plan)} steps):"]
    lines += [f"  {index} {step}" for index, step in enumerate(plan)]
    lines.append("Links (D: the fact demands the consumer; E: it enables it):")
    for link in explanation.links:
        lines.append(
            f"  {link.kind}-LINK({_producer(link.producer, plan)}, {link.fact}, "
            f"{_consumer(link.consumer, plan)})"
        )
    return "\n".join(lines) + "\n"


def to_json(explanation: Explanation) -> str:
    return json.dumps(explanation.to_json(), indent=2, ensure_ascii=False) + "\n"


def superfluous_warnings(explanation: Explanation) -> list[str]:
    return [
        f"warning: step {step} {explanation.plan[step]} is superfluous: a valid subsequence of "
        "the plan leaves it out, so its links may not read as intended"
        for step in explanation.superfluous_steps
    ]

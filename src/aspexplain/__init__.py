"""aspexplain: explain a task plan step by step with E-links and D-links computed in ASP.

The public names are loaded on first use (PEP 562), not when the package is imported: the
command line (`aspexplain.cli.run`) is reached through this package, and it must be able to turn a
Ctrl-C during start-up into one line and exit 130. That is only possible once its `main` runs,
so everything before it, this file included, imports nothing heavy (clingo takes most of the
start-up time).
"""

from __future__ import annotations

TYPE_CHECKING = False  # not `from typing import ...`: typing alone costs milliseconds
if TYPE_CHECKING:
    from typing import Any

    from aspexplain.api import explain, explain_task, facts, plan, validate_plan, whynot
    from aspexplain.errors import AspexplainError, InvalidPlanError, TimeLimitError
    from aspexplain.explanation import (
        GOAL,
        INIT,
        CausalLink,
        Demander,
        Explanation,
        Link,
        LinkGroup,
        Scheduled,
        Sentence,
        StepExplanation,
        StepSpan,
    )
    from aspexplain.interop.up import from_up
    from aspexplain.planning.contrast import Contrast
    from aspexplain.planning.planner import Planned
    from aspexplain.words.whynot import WhyNot

    __version__: str

_HOMES = {
    "explain": "api",
    "explain_task": "api",
    "facts": "api",
    "validate_plan": "api",
    "plan": "api",
    "from_up": "interop.up",
    "whynot": "api",
    "Contrast": "planning.contrast",
    "Planned": "planning.planner",
    "WhyNot": "words.whynot",
    "AspexplainError": "errors",
    "InvalidPlanError": "errors",
    "TimeLimitError": "errors",
    "GOAL": "explanation",
    "INIT": "explanation",
    "CausalLink": "explanation",
    "Demander": "explanation",
    "Explanation": "explanation",
    "Link": "explanation",
    "LinkGroup": "explanation",
    "Scheduled": "explanation",
    "Sentence": "explanation",
    "StepExplanation": "explanation",
    "StepSpan": "explanation",
}

__all__ = [
    "GOAL",
    "INIT",
    "AspexplainError",
    "CausalLink",
    "Contrast",
    "Demander",
    "Explanation",
    "InvalidPlanError",
    "Link",
    "LinkGroup",
    "Planned",
    "Scheduled",
    "Sentence",
    "StepExplanation",
    "StepSpan",
    "TimeLimitError",
    "WhyNot",
    "__version__",
    "explain",
    "explain_task",
    "facts",
    "from_up",
    "plan",
    "validate_plan",
    "whynot",
]


def __getattr__(name: str) -> Any:
    if name == "__version__":
        from aspexplain.version import installed_version

        value: Any = installed_version()
    elif name in _HOMES:
        from importlib import import_module

        value = getattr(import_module(f"aspexplain.{_HOMES[name]}"), name)
    else:
        raise AttributeError(f"module 'aspexplain' has no attribute '{name}'")
    globals()[name] = value  # later look-ups are plain attribute reads
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))

"""aspexplain: explain a task plan step by step with E-links and D-links computed in ASP."""

from importlib.metadata import PackageNotFoundError, version

from aspexplain.api import explain, explain_task, facts, validate_plan
from aspexplain.errors import AspexplainError, InvalidPlanError
from aspexplain.explanation import GOAL, INIT, CausalLink, Demander, Explanation, Link

try:
    __version__ = version("aspexplain")
except PackageNotFoundError:  # running from a source tree that was never installed
    __version__ = "0+unknown"

__all__ = [
    "GOAL",
    "INIT",
    "AspexplainError",
    "CausalLink",
    "Demander",
    "Explanation",
    "InvalidPlanError",
    "Link",
    "__version__",
    "explain",
    "explain_task",
    "facts",
    "validate_plan",
]

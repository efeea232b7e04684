"""unified-planning interop (the `aspexplain[up]` extra): `from_up(problem, plan)` explains a
UP `Problem` and `SequentialPlan`, and `AspexplainValidator` is a UP PlanValidator engine
whose result carries the explanation in its log messages.

Both go through UP's own PDDL writer, so what is explained is the PDDL that UP writes (its
names as the writer spells them). unified-planning is imported only here, and only when one
of them is used: the engine class is made on first use (the module's __getattr__), so that
`import aspexplain` never needs UP. Register the engine with

    env = unified_planning.environment.get_environment()
    env.factory.add_engine("aspexplain", "aspexplain.interop.up", "AspexplainValidator")

and validate with `PlanValidator(name="aspexplain")`: the status is VALID or INVALID (the
validator's message as an ERROR log message), and for a valid plan each step's paragraph is
an INFO log message, `step N (action): text`.
"""

from __future__ import annotations

from typing import Any

from aspexplain.api import explain
from aspexplain.errors import AspexplainError, UsageError
from aspexplain.explanation import Explanation

EXTRA = "aspexplain[up]"


def _writer(problem: Any) -> Any:
    try:
        from unified_planning.io import PDDLWriter
    except ImportError:
        raise UsageError(f"from_up needs unified-planning: pip install '{EXTRA}'") from None
    return PDDLWriter(problem)


def pddl_of(problem: Any, plan: Any) -> tuple[str, str, str]:
    """The domain, problem and plan as UP's PDDL writer writes them."""
    writer = _writer(problem)
    return writer.get_domain(), writer.get_problem(), writer.get_plan(plan)


def from_up(problem: Any, plan: Any, *, lexicon: str | None = None, shortcuts: bool = True,
            timeout: float | None = None) -> Explanation:
    """Explain a UP `SequentialPlan` of a UP `Problem`, as `aspexplain.explain` explains
    PDDL: through UP's PDDL writer (the names are the writer's)."""
    domain, problem_text, plan_text = pddl_of(problem, plan)
    return explain(domain, problem_text, plan_text, lexicon=lexicon, shortcuts=shortcuts,
                   timeout=timeout)


def _validator_class() -> type:
    import unified_planning.engines as engines
    from unified_planning.engines import mixins
    from unified_planning.engines.results import (
        LogLevel,
        LogMessage,
        ValidationResult,
        ValidationResultStatus,
    )
    from unified_planning.model import ProblemKind
    from unified_planning.plans import PlanKind

    class AspexplainValidator(engines.Engine, mixins.PlanValidatorMixin):
        """A UP PlanValidator: aspexplain's validator, and its explanation of a valid plan
        as INFO log messages, one per step."""

        def __init__(self, **options: Any) -> None:
            engines.Engine.__init__(self)
            mixins.PlanValidatorMixin.__init__(self)

        @property
        def name(self) -> str:
            return "aspexplain"

        @staticmethod
        def supports_plan(plan_kind: Any) -> bool:
            return bool(plan_kind == PlanKind.SEQUENTIAL_PLAN)

        @staticmethod
        def supported_kind() -> Any:
            kind = ProblemKind()
            kind.set_problem_class("ACTION_BASED")
            for typing in ("FLAT_TYPING", "HIERARCHICAL_TYPING"):
                kind.set_typing(typing)
            for condition in ("NEGATIVE_CONDITIONS", "DISJUNCTIVE_CONDITIONS", "EQUALITIES",
                              "EXISTENTIAL_CONDITIONS", "UNIVERSAL_CONDITIONS"):
                kind.set_conditions_kind(condition)
            for effect in ("CONDITIONAL_EFFECTS", "FORALL_EFFECTS"):
                kind.set_effects_kind(effect)
            return kind

        @staticmethod
        def supports(problem_kind: Any) -> bool:
            return bool(problem_kind <= AspexplainValidator.supported_kind())

        def _validate(self, problem: Any, plan: Any) -> Any:
            try:
                explanation = from_up(problem, plan)
            except AspexplainError as error:
                return ValidationResult(ValidationResultStatus.INVALID, self.name,
                                        [LogMessage(LogLevel.ERROR, str(error))])
            messages = [LogMessage(LogLevel.INFO, f"step {entry.step} {entry.action}: "
                                                  f"{entry.text}")
                        for entry in explanation.explanations if entry.action != "goal"]
            return ValidationResult(ValidationResultStatus.VALID, self.name, messages)

    return AspexplainValidator


_made: dict[str, type] = {}


def __getattr__(name: str) -> Any:
    if name == "AspexplainValidator":
        if name not in _made:
            try:
                _made[name] = _validator_class()
            except ImportError:
                raise UsageError(f"AspexplainValidator needs unified-planning: pip install "
                                 f"'{EXTRA}'") from None
        return _made[name]
    raise AttributeError(f"module 'aspexplain.interop.up' has no attribute '{name}'")

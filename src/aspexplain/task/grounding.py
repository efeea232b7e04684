"""Ground the plan's steps against the domain, and the problem's init and goal, into a `Task`.

Only the plan's own actions are grounded: each step's arguments are substituted into its schema.
An action's quantifiers are bounded once, at its first step (grounding_adl.MAX_GROUND_LITERALS),
and with a deadline (`--timeout`, counted from the start of the command) grounding stops at it.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

from aspexplain.deadline import Deadline
from aspexplain.errors import InvalidPlanError, PlanError
from aspexplain.pddl.domain import AtomTemplate, Domain, GroundLiteral, Problem, TypedName
from aspexplain.pddl.model import (
    Action,
    Condition,
    DurationTerm,
    EffectTemplate,
    FormulaTemplate,
    FunctionTerm,
    LiteralTemplate,
)
from aspexplain.pddl.plan import PlanStep
from aspexplain.task.grounding_adl import FormulaGrounder, ground_effects, split
from aspexplain.task.model import Atom, Conditional, Fact, Junction, Snap, Step, Task

if TYPE_CHECKING:  # decimal is imported by the functions that read or sum numbers: costs
    # and durations (a STRIPS plan without costs is grounded without it, issue 24's start-up)
    from decimal import Decimal


class _Names:
    """Canonical spellings of the problem's objects and the domain's predicates."""

    def __init__(self, domain: Domain, problem: Problem, deadline: Deadline) -> None:
        self.domain = domain
        self.objects: dict[str, TypedName] = {**domain.constants, **problem.objects}
        self.formulas = FormulaGrounder(domain, self.objects, self.atom, deadline)
        self.deadline = deadline
        self.bounded: set[str] = set()  # the actions whose expansion was bounded
        self.numbers = problem.numbers
        self.metric = problem.metric
        # a temporal plan: the domain has durative actions (design-temporal.md 1: a plan with
        # times for a sequential domain reads as today, its times ignored)
        self.temporal = any(a.durative is not None for a in domain.actions.values())

    def atom(self, predicate: str, args: tuple[str, ...]) -> Atom:
        name = self.domain.predicates[predicate].name.text
        return Atom(name, tuple(self.objects[a].name.text for a in args))

    def init_atoms(self, literals: tuple[GroundLiteral, ...]) -> list[Atom]:
        """`atom` for each of a problem's init facts (a million in a large problem), with
        the spellings looked up in dicts made once."""
        predicates = {key: p.name.text for key, p in self.domain.predicates.items()}
        if all(key == obj.name.text for key, obj in self.objects.items()):
            # a lower-case file: every name is spelled as its key, so the keys can be shared
            return [Atom(predicates[literal.predicate], literal.args)
                    for literal in literals if literal.predicate != "="]
        spelled = {key: obj.name.text for key, obj in self.objects.items()}.__getitem__
        return [Atom(predicates[literal.predicate], tuple(map(spelled, literal.args)))
                for literal in literals if literal.predicate != "="]


def _ground_atom(template: AtomTemplate, binding: dict[str, str], names: _Names) -> Atom:
    args = tuple(binding.get(term, term) for term in template.terms)
    return names.atom(template.predicate, args)


def _ground_step(index: int, written: PlanStep, domain: Domain, names: _Names) -> Step:
    label = "(" + " ".join((written.action, *written.args)) + ")"
    action = domain.actions.get(written.action.lower())
    if action is None:
        raise PlanError(f"step {index} {label}: unknown action '{written.action}'",
                        written.location)
    if len(written.args) != len(action.parameters):
        raise PlanError(
            f"step {index} {label}: action '{action.name.text}' takes "
            f"{len(action.parameters)} argument(s), given {len(written.args)}",
            written.location,
        )
    binding: dict[str, str] = {}
    for parameter, arg in zip(action.parameters, written.args, strict=True):
        obj = names.objects.get(arg.lower())
        if obj is None:
            raise PlanError(f"step {index} {label}: unknown object '{arg}'", written.location)
        if not any(domain.is_subtype(have, want) for have in obj.types for want in parameter.types):
            wanted = " or ".join(domain.type_names.get(t, t) for t in parameter.types)
            has = " or ".join(domain.type_names.get(t, t) for t in obj.types)
            raise PlanError(
                f"step {index} {label}: object '{obj.name.text}' is of type {has}, "
                f"but parameter {parameter.name.text} of '{action.name.text}' needs {wanted}",
                written.location,
            )
        binding[parameter.name.text.lower()] = arg.lower()
    if action.durative is not None:
        return _ground_durative(index, written, label, action, binding, names)
    if action.name.text not in names.bounded and (action.formulas or action.effects):
        names.formulas.refuse_blow_up((*action.formulas, *action.effects),
                                      f"action '{action.name.text}'")
        names.bounded.add(action.name.text)
    names.formulas.doing = f"grounding step {index} {label}"
    part = _ground_part(action.precondition, action.formulas, action.add, action.delete,
                        action.effects, binding, names)
    time = _time(written, label, index) if names.temporal else None
    if names.temporal and written.duration is not None and _number(
            written.duration, written, f"step {index} {label}: duration") != 0:
        raise PlanError(f"step {index} {label}: '{action.name.text}' is instantaneous, but the "
                        f"plan gives it a duration [{written.duration.strip()}]",
                        written.location)
    return Step(
        index=index,
        action=action.name.text,
        args=tuple(names.objects[a.lower()].name.text for a in written.args),
        precondition=part.precondition,
        add=part.add,
        delete=part.delete,
        line=written.location.line,
        failed_equalities=part.failed_equalities,
        formulas=part.formulas,
        conditional=part.conditional,
        time=time,
        cost=_cost(action, binding, names, label) if names.metric else None,
    )


def _cost(action: Action, binding: dict[str, str], names: _Names, label: str) -> Decimal:
    """What a step costs under a cost metric: the sum of its `(increase (total-cost) X)`
    amounts, 0 without any (as Fast Downward counts). Both are at least 0: the reader refuses
    a negative number, and a static function's negative values."""
    from decimal import Decimal

    total = Decimal(0)
    for term in action.cost:
        if isinstance(term, FunctionTerm):
            args = tuple(binding.get(t, t) for t in term.terms)
            value = names.numbers.get((term.name, args))
            if value is None:
                raise PlanError(f"{label}: its cost {_shown_term(term, binding, names)} is "
                                "given no value in :init", term.location)
            total += value
        else:
            total += term
    return total


class _Part(NamedTuple):
    precondition: tuple[Fact, ...]
    formulas: tuple[Junction, ...]
    add: tuple[Atom, ...]
    delete: tuple[Atom, ...]
    failed_equalities: tuple[str, ...]
    conditional: tuple[Conditional, ...]


def _ground_part(literals: tuple[LiteralTemplate, ...], templates: tuple[FormulaTemplate, ...],
                 adds: tuple[AtomTemplate, ...], deletes: tuple[AtomTemplate, ...],
                 effects: tuple[EffectTemplate, ...], binding: dict[str, str],
                 names: _Names) -> _Part:
    """A precondition (or a timed condition) and an effect, the step's arguments put in."""
    precondition: list[Fact] = []
    failed_equalities: list[str] = []
    for literal in literals:
        if literal.atom.predicate == "=":
            left, right = (binding.get(t, t) for t in literal.atom.terms)
            if (left == right) != literal.positive:
                shown = f"(= {names.objects[left].name.text} {names.objects[right].name.text})"
                failed_equalities.append(shown if literal.positive else f"(not {shown})")
            continue
        precondition.append(Fact(_ground_atom(literal.atom, binding, names), literal.positive))
    formulas = []
    for template in templates:
        parts = names.formulas.conjuncts((template,), binding)
        if parts is None:
            failed_equalities.append(_shown(template, binding, names))
            continue
        facts, junctions = split(parts)
        precondition += facts
        formulas += junctions
    add_atoms = [_ground_atom(a, binding, names) for a in adds]
    delete_atoms = [_ground_atom(a, binding, names) for a in deletes]
    more_add, more_delete, conditional = ground_effects(names.formulas, effects, binding)
    return _Part(tuple(dict.fromkeys(precondition)), tuple(dict.fromkeys(formulas)),
                 tuple(dict.fromkeys(add_atoms + more_add)),
                 tuple(dict.fromkeys(delete_atoms + more_delete)), tuple(failed_equalities),
                 tuple(conditional))


def _snap(part: _Part) -> Snap:
    return Snap(part.precondition, part.formulas, part.add, part.delete,
                part.failed_equalities)


# planners print three decimals: a duration is compared with its constraint this closely
DURATION_TOLERANCE = "0.001"


def _number(text: str, written: PlanStep, what: str) -> Decimal:
    from decimal import Decimal, InvalidOperation

    try:
        value = Decimal(text.strip())
    except InvalidOperation:
        raise PlanError(f"{what} '{text.strip()}' is not a number", written.location) from None
    if not value.is_finite():
        raise PlanError(f"{what} '{text.strip()}' is not a finite number", written.location)
    return value


def _time(written: PlanStep, label: str, index: int) -> Decimal:
    if written.time is None:
        raise PlanError(f"step {index} {label}: a temporal plan needs a time on every line, "
                        "such as '0.000: (action ...) [2.000]'", written.location)
    return _number(written.time, written, f"step {index} {label}: time")


def _ground_durative(index: int, written: PlanStep, label: str, action: Action,
                     binding: dict[str, str], names: _Names) -> Step:
    """A durative step: its start snap as the step's fields, its invariant and end beside."""
    from decimal import Decimal

    tolerance = Decimal(DURATION_TOLERANCE)
    timing = action.durative
    assert timing is not None
    names.formulas.doing = f"grounding step {index} {label}"
    time = _time(written, label, index)
    if written.duration is None:
        raise PlanError(f"step {index} {label}: the durative action '{action.name.text}' "
                        "needs a duration, such as '[2.000]' after the step",
                        written.location)
    duration = _number(written.duration, written, f"step {index} {label}: duration")
    if duration <= 0:
        raise PlanError(f"step {index} {label}: the duration {written.duration.strip()} is "
                        "not above 0 (PDDL 2.1 durations are positive)", written.location)
    for bound in timing.duration:
        value = _evaluate(bound.term, binding, names, index, label, written)
        fits = {"=": abs(duration - value) <= tolerance,
                "<=": duration <= value + tolerance,
                ">=": duration >= value - tolerance}[bound.relation]
        if not fits:
            raise InvalidPlanError(
                f"step {index} {label} [{_shown_decimal(time)}\N{EN DASH}"
                f"{_shown_decimal(time + duration)}]: the duration "
                f"{_shown_decimal(duration)} is outside the constraint "
                f"({bound.relation} ?duration {_shown_term(bound.term, binding, names)}), "
                f"which is {_shown_decimal(value)} here",
                written.location)
    start = _snap(_ground_part(timing.start.precondition, timing.start.formulas,
                               timing.start.add, timing.start.delete, timing.start.effects,
                               binding, names))
    invariant = _snap(_ground_part(timing.invariant.precondition, timing.invariant.formulas,
                                   (), (), (), binding, names))
    end = _snap(_ground_part(timing.end.precondition, timing.end.formulas, timing.end.add,
                             timing.end.delete, timing.end.effects, binding, names))
    return Step(
        index=index,
        action=action.name.text,
        args=tuple(names.objects[a.lower()].name.text for a in written.args),
        precondition=start.precondition,
        add=start.add,
        delete=start.delete,
        line=written.location.line,
        failed_equalities=start.failed_equalities,
        formulas=start.formulas,
        time=time,
        duration=duration,
        invariant=invariant,
        end=end,
    )


def _evaluate(term: DurationTerm, binding: dict[str, str], names: _Names, index: int,
              label: str, written: PlanStep) -> Decimal:
    """A duration term's value, exactly: functions from :init, + - * /."""
    from decimal import Decimal

    if isinstance(term, Decimal):
        return term
    if isinstance(term, FunctionTerm):
        args = tuple(binding.get(t, t) for t in term.terms)
        value = names.numbers.get((term.name, args))
        if value is None:
            raise PlanError(f"step {index} {label}: its duration needs "
                            f"{_shown_term(term, binding, names)}, which :init gives no "
                            "value", written.location)
        return value
    values = [_evaluate(p, binding, names, index, label, written) for p in term.parts]
    if term.op == "-" and len(values) == 1:
        return -values[0]
    if term.op == "+":
        return sum(values, Decimal(0))
    if term.op == "-":
        return values[0] - values[1]
    if term.op == "*":
        result = Decimal(1)
        for v in values:
            result *= v
        return result
    if values[1] == 0:
        raise PlanError(f"step {index} {label}: its duration divides by zero",
                        written.location)
    return values[0] / values[1]


def _shown_term(term: DurationTerm, binding: dict[str, str], names: _Names) -> str:
    from decimal import Decimal

    if isinstance(term, Decimal):
        return _shown_decimal(term)
    if isinstance(term, FunctionTerm):
        shown = [names.domain.functions[term.name][0].text]
        for t in term.terms:
            key = binding.get(t, t)
            shown.append(names.objects[key].name.text if key in names.objects else t)
        return "(" + " ".join(shown) + ")"
    return "(" + " ".join((term.op, *(_shown_term(p, binding, names) for p in term.parts))) + ")"


def _shown_decimal(value: Decimal) -> str:
    """A time or duration as a person writes it: 7.01, 2, 0.5 (no exponent, no trailing 0)."""
    text = format(value.normalize(), "f")
    return text


def _shown(template: Condition, binding: dict[str, str], names: _Names) -> str:
    """A precondition part as written, the step's arguments put in: for one that is false
    whatever the state."""
    if isinstance(template, LiteralTemplate):
        terms = (binding.get(t, t) for t in template.atom.terms)
        shown = " ".join(names.objects[t].name.text if t in names.objects else t for t in terms)
        atom = f"({template.atom.predicate} {shown})" if shown else f"({template.atom.predicate})"
        return atom if template.positive else f"(not {atom})"
    inner = " ".join(_shown(part, binding, names) for part in template.parts)
    if template.variables:
        bound = " ".join(v.name.text for v in template.variables)
        return f"({template.op} ({bound}) {inner})"
    return f"({template.op} {inner})"


def ground(domain: Domain, problem: Problem, plan: list[PlanStep],
           deadline: Deadline | None = None) -> Task:
    """Build the ground task: closed-world init, goal facts and the plan's steps; past the
    deadline, a TimeLimitError."""
    deadline = deadline or Deadline(None)
    names = _Names(domain, problem, deadline)
    init = names.init_atoms(problem.init)
    goal: list[Fact] = []
    for lit in problem.goal:
        if lit.predicate != "=":
            goal.append(Fact(names.atom(lit.predicate, lit.args), lit.positive))
        elif (lit.args[0] == lit.args[1]) != lit.positive:
            shown = "(= " + " ".join(names.objects[a].name.text for a in lit.args) + ")"
            if not lit.positive:
                shown = f"(not {shown})"
            raise InvalidPlanError(
                f"the goal can never be reached: it asks for {shown}",
                lit.location,
            )
    if problem.goal_formulas:
        names.formulas.refuse_blow_up(tuple(problem.goal_formulas), "the goal")
        names.formulas.doing = "grounding the goal"
    parts = names.formulas.conjuncts(problem.goal_formulas, {})
    if parts is None:
        shown = " ".join(_shown(f, {}, names) for f in problem.goal_formulas)
        raise InvalidPlanError(f"the goal can never be reached: it asks for {shown}",
                               problem.goal_formulas[0].location)
    facts, goal_formulas = split(parts)
    goal += facts
    steps: list[Step] = []
    for i, written in enumerate(plan):
        # worded at once, if at all: steps holds the steps done so far
        deadline.poll(1, lambda: f"grounding the plan's steps ({len(steps)} of {len(plan)} done)")
        steps.append(_ground_step(i, written, domain, names))
        if i and names.temporal:
            before, now = steps[-2].time, steps[-1].time
            assert before is not None and now is not None
            if now < before:
                raise PlanError(
                    f"step {i} {steps[-1]} starts at {_shown_decimal(now)}, before step {i - 1} "
                    f"({_shown_decimal(before)}): steps are numbered in the order they start, "
                    "so sort the plan by start time", written.location)
    return Task.build(init, goal, steps, goal_formulas)

"""Ground the plan's steps against the domain, and the problem's init and goal, into a `Task`.

Only the plan's own actions are grounded: each step's arguments are substituted into its schema.
An action's quantifiers are bounded once, at its first step (grounding_adl.MAX_GROUND_LITERALS),
and with a deadline (`--timeout`, counted from the start of the command) grounding stops at it.
"""

from __future__ import annotations

from aspexplain.deadline import Deadline
from aspexplain.errors import InvalidPlanError, PlanError
from aspexplain.pddl.domain import AtomTemplate, Domain, GroundLiteral, Problem, TypedName
from aspexplain.pddl.model import Condition, LiteralTemplate
from aspexplain.pddl.plan import PlanStep
from aspexplain.task.grounding_adl import FormulaGrounder, ground_effects, split
from aspexplain.task.model import Atom, Fact, Step, Task


class _Names:
    """Canonical spellings of the problem's objects and the domain's predicates."""

    def __init__(self, domain: Domain, problem: Problem, deadline: Deadline) -> None:
        self.domain = domain
        self.objects: dict[str, TypedName] = {**domain.constants, **problem.objects}
        self.formulas = FormulaGrounder(domain, self.objects, self.atom, deadline)
        self.deadline = deadline
        self.bounded: set[str] = set()  # the actions whose expansion was bounded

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
    if action.name.text not in names.bounded and (action.formulas or action.effects):
        names.formulas.refuse_blow_up((*action.formulas, *action.effects),
                                      f"action '{action.name.text}'")
        names.bounded.add(action.name.text)
    names.formulas.doing = f"grounding step {index} {label}"
    precondition: list[Fact] = []
    failed_equalities: list[str] = []
    for literal in action.precondition:
        if literal.atom.predicate == "=":
            left, right = (binding.get(t, t) for t in literal.atom.terms)
            if (left == right) != literal.positive:
                shown = f"(= {names.objects[left].name.text} {names.objects[right].name.text})"
                failed_equalities.append(shown if literal.positive else f"(not {shown})")
            continue
        precondition.append(Fact(_ground_atom(literal.atom, binding, names), literal.positive))
    formulas = []
    for template in action.formulas:
        parts = names.formulas.conjuncts((template,), binding)
        if parts is None:
            failed_equalities.append(_shown(template, binding, names))
            continue
        facts, junctions = split(parts)
        precondition += facts
        formulas += junctions
    add_atoms = [_ground_atom(a, binding, names) for a in action.add]
    delete_atoms = [_ground_atom(a, binding, names) for a in action.delete]
    more_add, more_delete, conditional = ground_effects(names.formulas, action.effects, binding)
    add = tuple(dict.fromkeys(add_atoms + more_add))
    delete = tuple(dict.fromkeys(delete_atoms + more_delete))
    return Step(
        index=index,
        action=action.name.text,
        args=tuple(names.objects[a.lower()].name.text for a in written.args),
        precondition=tuple(dict.fromkeys(precondition)),
        add=add,
        delete=delete,
        line=written.location.line,
        failed_equalities=tuple(failed_equalities),
        formulas=tuple(dict.fromkeys(formulas)),
        conditional=tuple(conditional),
    )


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
    return Task.build(init, goal, steps, goal_formulas)

"""Write a ground task as ASP instance facts (the format is documented in asp/README.md)."""

from __future__ import annotations

import operator
from collections.abc import Collection, Iterable

from aspexplain.deadline import Deadline
from aspexplain.task.model import FALSE, Atom, Fact, Formula, Junction, Step, Task

_WRITING = "writing the plan's ASP instance"
# the first line of a temporal plan's instance: the encodings for it are temporal_*.lp
TEMPORAL_HEADER = "% aspexplain facts: one valid temporal plan"


def is_temporal(instance: str) -> bool:
    return instance.startswith(TEMPORAL_HEADER)


def quote(text: str) -> str:
    """An ASP string term for `text`."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def fact_term(fact: Fact) -> str:
    return f"{'pos' if fact.positive else 'neg'}({quote(str(fact.atom))})"


def atom_term(atom: Atom) -> str:
    return quote(str(atom))


class _Nodes:
    """Numbers the and/or nodes of formulas, each distinct node once, and writes them."""

    def __init__(self, lines: list[str], deadline: Deadline) -> None:
        self.lines = lines
        self.numbers: dict[Junction, int] = {}
        self.deadline = deadline

    def term(self, formula: Formula) -> str:
        """The term for a formula: a fact term, or its node's number (written first)."""
        if isinstance(formula, Fact):
            return fact_term(formula)
        number = self.numbers.get(formula)
        if number is None:
            self.deadline.poll(1 + len(formula.parts), lambda: _WRITING)
            parts = [self.term(part) for part in formula.parts]
            number = self.numbers[formula] = len(self.numbers)
            self.lines.append(f"formula({number},{formula.kind}).")
            self.lines += [f"part({number},{part})." for part in parts]
        return str(number)


class _Fixed:
    """Formulas evaluated over atoms whose values are fixed (`values`), the others left as
    they are: each formula becomes True, False, a fact or a smaller junction. Once per
    formula object: the steps of one action with the same arguments share theirs."""

    def __init__(self, values: dict[Atom, bool]) -> None:
        self.values = values
        self._known: dict[int, Formula | bool] = {}

    def formula(self, formula: Formula) -> Formula | bool:
        if isinstance(formula, Fact):
            value = self.values.get(formula.atom)
            return formula if value is None else value == formula.positive
        known = self._known.get(id(formula))
        if known is None:
            known = self._known[id(formula)] = self._junction(formula)
        return known

    def _junction(self, formula: Junction) -> Formula | bool:
        # an `and` is False with a False part, an `or` True with a True one; the other
        # constant drops out
        absorbing = formula.kind == "or"
        parts: list[Formula] = []
        for part in formula.parts:
            value = self.formula(part)
            if value is absorbing:
                return absorbing
            if not isinstance(value, bool):
                parts.append(value)
        if len(parts) == len(formula.parts) and all(map(operator.is_, parts, formula.parts)):
            return formula  # nothing in it is fixed
        if not parts:
            return not absorbing
        return parts[0] if len(parts) == 1 else Junction(formula.kind, tuple(parts))

    def conjuncts(self, formulas: Iterable[Formula]) -> list[Formula] | None:
        """A conjunction's parts left over (facts and junctions), or None: it is False."""
        if not self.values:
            return list(formulas)
        left: list[Formula] = []
        for formula in formulas:
            value = self.formula(formula)
            if value is False:
                return None
            if value is not True:
                assert not isinstance(value, bool)
                left.append(value)
        return left


def fixed_values(task: Task, flips: Collection[Atom]) -> dict[Atom, bool]:
    """The atoms that hold as in the initial state in every run of the plan's steps in which
    at most the atoms in `flips` are negated: those no step writes (by an effect of any kind)
    and not in `flips`, each with its initial value."""
    written: set[Atom] = set()
    for step in task.steps:
        written.update(step.add, step.delete)
        for effect in step.conditional:
            written.update(effect.add, effect.delete)
    return {a: a in task.init for a in task.atoms if a not in written and a not in flips}


def cost_scale(task: Task) -> int:
    """The power of ten that makes every step's cost an integer (1 for integral costs), for
    cost/2: ASP sums integers."""
    places = 0
    for step in task.steps:
        if step.cost is not None:
            exponent = step.cost.normalize().as_tuple().exponent
            assert isinstance(exponent, int)  # costs are finite (the reader's read_number)
            places = max(places, -exponent)
    return 10 ** places


def scaled_cost(step: Step, scale: int) -> int:
    """A step's cost as cost/2 gives it (1 without a cost metric)."""
    return scale if step.cost is None else int(step.cost * scale)


def instance_facts(task: Task, deadline: Deadline | None = None, costs: bool = False,
                   flips: Collection[Atom] | None = None) -> str:
    """The instance: plan length, steps, fact universe, init, goal, preconditions and effects;
    with `costs`, the planner's (`aspexplain plan --format facts`), each step's cost/2 under a
    cost metric (the explanation's links ignore costs, so its instance has none).

    With `flips`, the instance of a program whose runs negate at most the atoms in `flips`
    (the questions of one chunk; none for the superfluous steps): the atoms fixed_values
    gives hold as initially in each of its runs, so the preconditions, goals, formulas and
    conditions are evaluated over them and only what is left is written. A condition that is
    False drops its effect; one that is True leaves cond/2 alone, an effect that fires
    whenever its step runs. The program's answers are those of the whole instance, and it is
    smaller: airport's conditional effects read static is-blocked facts (7,060 of p04's
    7,140 cond_pre/3), miconic's formulas static destin and origin facts. A temporal plan's
    instance is written whole.

    The first line says what follows, every predicate with its arity, and where the format is
    described, so a file of facts read on its own says what it is. Past `deadline`, polled as
    the lines are made, a TimeLimitError.
    """
    deadline = deadline or Deadline(None)
    deadline.poll(len(task.atoms) + len(task.init), lambda: _WRITING)
    if task.temporal:
        return _temporal_facts(task, deadline)
    fixed = _Fixed({} if flips is None else fixed_values(task, flips))
    lines = [
        "% aspexplain facts: one valid plan as ASP instance facts: length/1, atom/1 (the fact "
        "universe), init/1, goal/1, and per step step/2, pre/2, add/2, del/2 "
        "(format: asp/README.md in aspexplain's sources)",
        f"length({len(task.steps)}).",
    ]
    lines += [f"atom({atom_term(a)})." for a in task.atoms]
    lines += [f"init({atom_term(a)})." for a in sorted(task.init)]
    if task.adl:
        lines.insert(1, "% beyond STRIPS: formula/2, part/2, pre_formula/2, goal_formula/1, "
                        "cond/2, cond_pre/3, cond_formula/3, cond_add/3, cond_del/3")
    nodes = _Nodes(lines, deadline)
    goal = fixed.conjuncts((*task.goal, *task.goal_formulas))
    _conjunction(lines, nodes, goal, "goal({})", "goal_formula({})")
    costs = costs and any(step.cost is not None for step in task.steps)
    scale = cost_scale(task) if costs else 1
    if costs:
        lines.append("% cost/2: each action's cost under the metric (total-cost)"
                     + (f", times {scale}" if scale != 1 else ""))
    for step in task.steps:
        t = step.index
        deadline.poll(1 + len(step.precondition) + len(step.add) + len(step.delete)
                      + len(step.conditional), lambda: _WRITING)
        lines.append(f"% step {t}")
        lines.append(f"step({t},{quote(str(step))}).")
        precondition = fixed.conjuncts((*step.precondition, *step.formulas))
        _conjunction(lines, nodes, precondition, f"pre({{}},{t})", f"pre_formula({{}},{t})")
        lines += [f"add({atom_term(a)},{t})." for a in step.add]
        lines += [f"del({atom_term(a)},{t})." for a in step.delete]
        if costs:
            lines.append(f"cost({t},{scaled_cost(step, scale)}).")
        for e, effect in enumerate(step.conditional):
            condition = fixed.conjuncts(effect.condition)
            if condition is None:
                continue  # it never fires
            lines.append(f"cond({e},{t}).")
            for part in condition:  # in order: each node is written before its first use
                kind = "cond_pre" if isinstance(part, Fact) else "cond_formula"
                lines.append(f"{kind}({e},{nodes.term(part)},{t}).")
            lines += [f"cond_add({e},{atom_term(a)},{t})." for a in effect.add]
            lines += [f"cond_del({e},{atom_term(a)},{t})." for a in effect.delete]
    return "\n".join(lines) + "\n"


class Specialised:
    """The instances of one task's programs, given the atoms their runs may negate
    (instance_facts with `flips`); `whole` (the instance as written) for a temporal plan,
    whose instance is always written whole.

    The instance depends only on the flips that no step writes, so the last one written is
    kept: consecutive chunks whose questions negate the same such atoms (often none) share
    it, rather than writing the plan again (0.16 s for hanoi p02)."""

    def __init__(self, task: Task, whole: str) -> None:
        self.task = task
        self.whole = whole
        self.static = frozenset(() if task.temporal else fixed_values(task, ()))
        self._last: tuple[frozenset[Atom], str] | None = None

    def __call__(self, flips: Collection[Atom]) -> str:
        if self.task.temporal:
            return self.whole
        key = self.static.intersection(flips)
        if self._last is None or self._last[0] != key:
            self._last = key, instance_facts(self.task, flips=key)
        return self._last[1]


def _conjunction(lines: list[str], nodes: _Nodes, conjuncts: list[Formula] | None,
                 fact: str, formula: str) -> None:
    """The facts of a conjunction (None: False, a formula that never holds) by the patterns
    `fact` and `formula`, each with a {} for a fact's term or a node's number: the facts
    first, then the nodes, then the formula lines that name them."""
    parts = [FALSE] if conjuncts is None else conjuncts
    lines += [fact.format(fact_term(p)) + "." for p in parts if isinstance(p, Fact)]
    numbers = [nodes.term(p) for p in parts if isinstance(p, Junction)]
    lines += [formula.format(number) + "." for number in numbers]


def _temporal_facts(task: Task, deadline: Deadline) -> str:
    """A temporal plan's instance (asp/lib/temporal_input.lp): the happenings take the place
    of the steps as the points of time, and each step says which happenings are its snaps."""
    # the timeline (and decimal) is imported for a temporal plan only: issue 24's start-up
    from aspexplain.task.timeline import Timeline, shown_time

    timeline = Timeline(task)
    lines = [
        f"{TEMPORAL_HEADER} as ASP instance facts: length/1 (the "
        "happenings), atom/1, init/1, goal/1, per step step/2, invariant/2, during/2, "
        "read_point/2, and per happening happening/3, pre/2, add/2, del/2 "
        "(format: asp/README.md in aspexplain's sources)",
        f"length({timeline.m}).",
    ]
    lines += [f"atom({atom_term(a)})." for a in task.atoms]
    lines += [f"init({atom_term(a)})." for a in sorted(task.init)]
    nodes = _Nodes(lines, deadline)
    lines += [f"goal({fact_term(f)})." for f in task.goal]
    lines += [f"goal_formula({nodes.term(f)})." for f in task.goal_formulas]
    for step in task.steps:
        j = step.index
        deadline.poll(1 + len(step.precondition), lambda: _WRITING)
        lines.append(f"% step {j}")
        lines.append(f"step({j},{quote(str(step))}).")
        if step.invariant is not None and (step.invariant.precondition
                                           or step.invariant.formulas):
            lines += [f"invariant({fact_term(f)},{j})." for f in step.invariant.precondition]
            lines += [f"inv_formula({nodes.term(f)},{j})." for f in step.invariant.formulas]
            a, b = timeline.interval[j]
            lines += [f"during({j},{k})." for k in range(a, b + 1)]
            lines.append(f"read_point({j},{a}).")
    for k, h in enumerate(timeline.happenings):
        snap = timeline.snap(k)
        lines.append(f"% happening {k} at {shown_time(h.time)}")
        lines.append(f"happening({k},{h.step},{h.snap}).")
        lines += [f"pre({fact_term(f)},{k})." for f in snap.precondition]
        lines += [f"pre_formula({nodes.term(f)},{k})." for f in snap.formulas]
        lines += [f"add({atom_term(a)},{k})." for a in snap.add]
        lines += [f"del({atom_term(a)},{k})." for a in snap.delete]
    return "\n".join(lines) + "\n"

"""Write a ground task as ASP instance facts (the format is documented in asp/README.md)."""

from __future__ import annotations

from aspexplain.deadline import Deadline
from aspexplain.task.model import Atom, Fact, Formula, Junction, Task

_WRITING = "writing the plan's ASP instance"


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


def instance_facts(task: Task, deadline: Deadline | None = None) -> str:
    """The instance: plan length, steps, fact universe, init, goal, preconditions and effects.

    The first line says what follows, every predicate with its arity, and where the format is
    described, so a file of facts read on its own says what it is. Past `deadline`, polled as
    the lines are made, a TimeLimitError.
    """
    deadline = deadline or Deadline(None)
    deadline.poll(len(task.atoms) + len(task.init), lambda: _WRITING)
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
    lines += [f"goal({fact_term(f)})." for f in task.goal]
    lines += [f"goal_formula({nodes.term(f)})." for f in task.goal_formulas]
    for step in task.steps:
        t = step.index
        deadline.poll(1 + len(step.precondition) + len(step.add) + len(step.delete)
                      + len(step.conditional), lambda: _WRITING)
        lines.append(f"% step {t}")
        lines.append(f"step({t},{quote(str(step))}).")
        lines += [f"pre({fact_term(f)},{t})." for f in step.precondition]
        lines += [f"pre_formula({nodes.term(f)},{t})." for f in step.formulas]
        lines += [f"add({atom_term(a)},{t})." for a in step.add]
        lines += [f"del({atom_term(a)},{t})." for a in step.delete]
        for e, effect in enumerate(step.conditional):
            lines.append(f"cond({e},{t}).")
            for part in effect.condition:
                kind = "cond_pre" if isinstance(part, Fact) else "cond_formula"
                lines.append(f"{kind}({e},{nodes.term(part)},{t}).")
            lines += [f"cond_add({e},{atom_term(a)},{t})." for a in effect.add]
            lines += [f"cond_del({e},{atom_term(a)},{t})." for a in effect.delete]
    return "\n".join(lines) + "\n"

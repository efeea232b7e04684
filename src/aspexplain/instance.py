"""Write a ground task as ASP instance facts (the format is documented in asp/README.md)."""

from __future__ import annotations

from aspexplain.task import Atom, Fact, Task


def quote(text: str) -> str:
    """An ASP string term for `text`."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'


def fact_term(fact: Fact) -> str:
    return f"{'pos' if fact.positive else 'neg'}({quote(str(fact.atom))})"


def atom_term(atom: Atom) -> str:
    return quote(str(atom))


def instance_facts(task: Task) -> str:
    """The instance: plan length, steps, fact universe, init, goal, preconditions and effects.

    The first line says what follows, every predicate with its arity, and where the format is
    described, so a file of facts read on its own says what it is.
    """
    lines = [
        "% aspexplain facts: one valid plan as ASP instance facts: length/1, atom/1 (the fact "
        "universe), init/1, goal/1, and per step step/2, pre/2, add/2, del/2 "
        "(format: asp/README.md in aspexplain's sources)",
        f"length({len(task.steps)}).",
    ]
    lines += [f"atom({atom_term(a)})." for a in task.atoms]
    lines += [f"init({atom_term(a)})." for a in sorted(task.init)]
    lines += [f"goal({fact_term(f)})." for f in task.goal]
    for step in task.steps:
        t = step.index
        lines.append(f"% step {t}")
        lines.append(f"step({t},{quote(str(step))}).")
        lines += [f"pre({fact_term(f)},{t})." for f in step.precondition]
        lines += [f"add({atom_term(a)},{t})." for a in step.add]
        lines += [f"del({atom_term(a)},{t})." for a in step.delete]
    return "\n".join(lines) + "\n"

"""Property: on random small ADL plans, the ASP gives exactly what the brute-force reference
gives (design-adl.md).

Random problems have preconditions and goals that are formulas (and, or, not, imply, exists,
forall, equality), disjunctions with both sides true, quantifiers over a type with no objects,
conditional effects (some under a forall) whose conditions read atoms that other steps or a
negated fact change, so that an effect can fire in the plan but not in a counterfactual run,
toggles, and steps that repeat an earlier action, so that the greedy shortcut fails and the
search's witnesses are reused. They are written as PDDL text and explained as the public API
does it; the plain ASP search (no shortcuts) is compared as well. Each property test reports
how many of its cases took each path (decisions.PATHS) and fails if one it must reach was
not taken.
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import strategies as st

from aspexplain.api import explain_task
from aspexplain.decide.decided import PATHS, Decisions
from aspexplain.explanation import Explanation
from aspexplain.task.model import Task
from aspexplain.task.sources import load
from aspexplain.task.validate import validate
from conftest import DATA, PathsTaken, run_cli
from reference import assert_agrees

THINGS = ("a", "b")  # type thing; type ghost has no objects
ATOMS = ("(p a)", "(p b)", "(q)", "(r a b)", "(r b a)")
BODIES = ("(p ?x)", "(r ?x a)", "(r b ?x)")  # a quantifier's body, over ?x

# a formula: ("lit", atom, positive) | ("eq", x, y) | ("not", f) | (op, [f...]) for and/or |
# ("imply", f, g) | ("forall"/"exists", type, body, positive)
Tree = tuple


def _holds(tree: Tree, state: set[str]) -> bool:
    kind = tree[0]
    if kind == "lit":
        return (tree[1] in state) == tree[2]
    if kind == "eq":
        return tree[1] == tree[2]
    if kind == "not":
        return not _holds(tree[1], state)
    if kind == "and":
        return all(_holds(t, state) for t in tree[1])
    if kind == "or":
        return any(_holds(t, state) for t in tree[1])
    if kind == "imply":
        return not _holds(tree[1], state) or _holds(tree[2], state)
    objects = THINGS if tree[1] == "thing" else ()
    values = [(tree[2].replace("?x", o) in state) == tree[3] for o in objects]
    return all(values) if kind == "forall" else any(values)


def _pddl(tree: Tree) -> str:
    kind = tree[0]
    if kind == "lit":
        return tree[1] if tree[2] else f"(not {tree[1]})"
    if kind == "eq":
        return f"(= {tree[1]} {tree[2]})"
    if kind == "not":
        return f"(not {_pddl(tree[1])})"
    if kind in ("and", "or"):
        return f"({kind} {' '.join(_pddl(t) for t in tree[1])})"
    if kind == "imply":
        return f"(imply {_pddl(tree[1])} {_pddl(tree[2])})"
    body = tree[2] if tree[3] else f"(not {tree[2]})"
    return f"({kind} (?x - {tree[1]}) {body})"


@st.composite
def formulas(draw: st.DrawFn, depth: int = 2) -> Tree:
    choice = draw(st.integers(0, 7 if depth else 2))
    if choice <= 1:
        return ("lit", draw(st.sampled_from(ATOMS)), draw(st.booleans()))
    if choice == 2:
        return ("eq", draw(st.sampled_from(THINGS)), draw(st.sampled_from(THINGS)))
    if choice == 3:
        return ("not", draw(formulas(depth - 1)))
    if choice in (4, 5):
        parts = draw(st.lists(formulas(depth - 1), min_size=1, max_size=3))
        return ("and" if choice == 4 else "or", parts)
    if choice == 6:
        return ("imply", draw(formulas(depth - 1)), draw(formulas(depth - 1)))
    return (draw(st.sampled_from(("forall", "exists"))), draw(st.sampled_from(("thing", "ghost"))),
            draw(st.sampled_from(BODIES)), draw(st.booleans()))


@st.composite
def true_formula(draw: st.DrawFn, state: set[str]) -> Tree:
    """A formula that holds in `state`: drawn, or else one of its disjunctions with a true
    literal (and sometimes two true disjuncts)."""
    tree = draw(formulas())
    if _holds(tree, state):
        return tree
    true_literals = [("lit", a, a in state) for a in ATOMS]
    extra = draw(st.lists(st.sampled_from(true_literals), min_size=1, max_size=2))
    return ("or", [tree, *extra])


@dataclass(frozen=True)
class RandomPlan:
    domain: str
    problem: str
    plan: str


# an effect: (condition, atom, positive); an unconditional one has the condition ("and", [])
Effect = tuple[Tree, str, bool]
ALWAYS: Tree = ("and", [])


@dataclass(frozen=True)
class Action:
    precondition: Tree
    effects: tuple[Effect, ...]
    # for every thing ?x: when (p ?x) holds (positive) or not, (p ?x) goes and (r ?x a) comes
    forall: bool | None

    def apply(self, state: set[str]) -> set[str]:
        adds: set[str] = set()
        deletes: set[str] = set()
        for condition, atom, positive in self.effects:
            if _holds(condition, state):
                (adds if positive else deletes).add(atom)
        if self.forall is not None:
            for thing in THINGS:
                if (f"(p {thing})" in state) == self.forall:
                    deletes.add(f"(p {thing})")
                    adds.add(f"(r {thing} a)")
        return (state - deletes) | adds  # an atom both added and deleted is added

    def pddl(self, name: str) -> str:
        effects = []
        for condition, atom, positive in self.effects:
            literal = atom if positive else f"(not {atom})"
            effects.append(literal if condition == ALWAYS
                           else f"(when {_pddl(condition)} {literal})")
        if self.forall is not None:
            test = "(p ?x)" if self.forall else "(not (p ?x))"
            effects.append(f"(forall (?x - thing) (when {test} (and (not (p ?x)) (r ?x a))))")
        return (f"(:action {name} :parameters () :precondition {_pddl(self.precondition)}"
                f" :effect (and {' '.join(effects)}))")


@st.composite
def actions(draw: st.DrawFn, state: set[str]) -> Action:
    """An action applicable in `state`."""
    precondition = draw(true_formula(state)) if draw(st.booleans()) else ALWAYS
    effects: list[Effect] = []
    for atom in ATOMS:
        kind = draw(st.integers(0, 6))
        if kind <= 1:
            effects.append((ALWAYS, atom, kind == 0))
        elif kind == 2:  # a toggle: what it makes depends on the state it runs in
            effects += [(("lit", atom, True), atom, False), (("lit", atom, False), atom, True)]
    for _ in range(draw(st.integers(0, 2))):
        effects.append((draw(formulas(1)), draw(st.sampled_from(ATOMS)), draw(st.booleans())))
    forall = draw(st.booleans()) if draw(st.booleans()) else None
    return Action(precondition, tuple(effects), forall)


@st.composite
def random_plans(draw: st.DrawFn) -> RandomPlan:
    """A valid plan of up to 8 steps. A step is a new action, or again one of the earlier
    ones that applies (its effects then fire as the state has it): repeated steps and
    toggles make the greedy run fail where a subsequence works, so that questions reach the
    search and its witnesses are reused."""
    state = {a for a in ATOMS if draw(st.booleans())}
    init = sorted(state)
    defined: list[Action] = []
    plan = []
    for _ in range(draw(st.integers(min_value=0, max_value=10))):
        again = [i for i, a in enumerate(defined) if _holds(a.precondition, state)]
        if again and draw(st.integers(0, 2)):  # an earlier action again, 2 times in 3
            index = draw(st.sampled_from(again))
        else:
            defined.append(draw(actions(state)))
            index = len(defined) - 1
        state = defined[index].apply(state)
        plan.append(f"(act{index})")
    goal = draw(true_formula(state)) if draw(st.integers(0, 3)) else ALWAYS
    domain = (
        "(define (domain random) (:requirements :adl) (:types thing ghost)"
        f" (:constants {' '.join(THINGS)} - thing)"
        " (:predicates (p ?x - thing) (q) (r ?x ?y - thing)) "
        + " ".join(a.pddl(f"act{i}") for i, a in enumerate(defined)) + ")"
    )
    problem = (f"(define (problem random-p) (:domain random) (:init {' '.join(init)})"
               f" (:goal {_pddl(goal)}))")
    return RandomPlan(domain, problem, ";".join(plan))


def _explained(example: RandomPlan, decisions: Decisions) -> tuple[Explanation, Task]:
    """Explained as aspexplain.explain does it, with what was decided and how kept."""
    loaded = load(example.domain, example.problem, example.plan)
    validate(loaded.task, loaded.plan_name)
    return explain_task(loaded.task, decisions=decisions), loaded.task


def _issue_26_case() -> RandomPlan:
    # a plan whose witnesses are reused: AdlLiterals.greedy_over once took two arguments
    # where the pool gives three, and this crashed (issue 26)
    folder = DATA / "adl-witness-reuse"
    return RandomPlan(*((folder / name).read_text()
                        for name in ("domain.pddl", "problem.pddl", "plan")))


def test_asp_equals_brute_force_on_adl(paths_taken: PathsTaken) -> None:
    def body(example: RandomPlan, decisions: Decisions) -> None:
        explanation, task = _explained(example, decisions)
        assert_agrees(explanation, task)

    # READ_BEFORE takes necessity for sure: (finish) alone makes the goal (g), and (set) alone
    # may make its precondition (q), by a conditional effect
    paths_taken.check(random_plans(), body, 300, _issue_26_case(), READ_BEFORE)
    # necessity too: the fixpoint of runs/necessity.py on what ADL steps surely need and make
    paths_taken.require(*PATHS)


def test_a_plan_whose_witnesses_are_reused_agrees_with_brute_force() -> None:
    decisions = Decisions()
    explanation, task = _explained(_issue_26_case(), decisions)
    assert decisions.paths["reuse"]
    assert_agrees(explanation, task)


def test_a_plan_whose_witnesses_are_reused_explains_on_the_command_line() -> None:
    folder = DATA / "adl-witness-reuse"
    result = run_cli("explain", *(str(folder / n) for n in ("domain.pddl", "problem.pddl",
                                                              "plan")))
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("0 (act2 b1)\n")


# A step before the negated fact reads it in an effect's condition: that step must see the fact
# as the plan has it (asp/lib/run.lp, own_point/1). (p) demands step 1: without it, the kept
# step 2 still finds (q), which step 0 made because (p) held then.
READ_BEFORE = RandomPlan(
    "(define (domain d) (:requirements :adl) (:predicates (p) (q) (g) (h))"
    " (:action set :parameters () :precondition (and) :effect (when (p) (q)))"
    " (:action other :parameters () :precondition (and) :effect (h))"
    " (:action finish :parameters () :precondition (q) :effect (g)))",
    "(define (problem d-p) (:domain d) (:init (p)) (:goal (g)))",
    "(set);(other);(finish)",
)


def test_plain_search_equals_shortcuts_on_adl(paths_taken: PathsTaken) -> None:
    def body(example: RandomPlan, decisions: Decisions) -> None:
        task = load(example.domain, example.problem, example.plan).task
        assert explain_task(task, shortcuts=False) == explain_task(task, decisions=decisions)

    paths_taken.check(random_plans(), body, 100, READ_BEFORE, _issue_26_case())
    paths_taken.require("reuse", "search")

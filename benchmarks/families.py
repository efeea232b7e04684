"""Generated problems for the benchmark and the tests, and the paper tool's algorithm.

- doors(k): k doors in a row; open door i, move through, close it; the goal is the last room
  with every door closed (3k steps).
- sat_reduction(clauses, variables): the paper's appendix reduction from 3SAT. The fact (p)
  before step 0 demands step 0 exactly when the formula is satisfiable.
- toggles(n): n repeated (toggle) steps that each make (on) true, then (finish), which needs
  it. Every toggle produces (on) for every later consumer: n*n links, and every toggle is
  superfluous.
- grid(side, steps): visitall on a side x side grid (IPC layout: one object and one fact per
  line), the robot walking `steps` cells along the first row; side 550 gives a 50 MB problem,
  for the reader's speed and memory.
- paper_demanders(task): the algorithm of the paper's own tool (existenzquantor/
  plan-explainer): negate the fact, then recursively try deleting each remaining step in turn,
  without memoisation.
"""

from __future__ import annotations

import random
import time
from dataclasses import dataclass

from aspexplain.task.model import Atom, Fact, Step, Task


@dataclass(frozen=True)
class Problem:
    """A generated triple: PDDL domain and problem text, and the plan as IPC text."""

    name: str
    domain: str
    problem: str
    plan: str


def doors(k: int) -> Problem:
    rooms = [f"room{i}" for i in range(k + 1)]
    door_names = [f"door{i}" for i in range(1, k + 1)]
    domain = """(define (domain doors)
  (:requirements :strips :typing :negative-preconditions)
  (:types room door)
  (:predicates (at ?r - room) (open ?d - door) (links ?d - door ?from ?to - room))
  (:action open-door :parameters (?d - door)
    :precondition (not (open ?d)) :effect (open ?d))
  (:action close-door :parameters (?d - door)
    :precondition (open ?d) :effect (not (open ?d)))
  (:action move :parameters (?from ?to - room ?d - door)
    :precondition (and (at ?from) (open ?d) (links ?d ?from ?to))
    :effect (and (not (at ?from)) (at ?to))))
"""
    links = " ".join(f"(links {d} {rooms[i]} {rooms[i + 1]})" for i, d in enumerate(door_names))
    closed = " ".join(f"(not (open {d}))" for d in door_names)
    problem = f"""(define (problem doors-{k}) (:domain doors)
  (:objects {' '.join(rooms)} - room {' '.join(door_names)} - door)
  (:init (at room0) {links})
  (:goal (and (at {rooms[-1]}) {closed})))
"""
    plan = []
    for i, door in enumerate(door_names):
        plan += [f"(open-door {door})", f"(move {rooms[i]} {rooms[i + 1]} {door})",
                 f"(close-door {door})"]
    return Problem(f"doors-{k}", domain, problem, "\n".join(plan) + "\n")


def toggles(n: int) -> Problem:
    domain = """(define (domain toggle) (:requirements :strips)
  (:predicates (on) (done))
  (:action toggle :effect (on))
  (:action finish :precondition (on) :effect (done)))
"""
    problem = "(define (problem toggles) (:domain toggle) (:init) (:goal (done)))\n"
    return Problem(f"toggles-{n}", domain, problem, "(toggle)\n" * n + "(finish)\n")


GRID_DOMAIN = """(define (domain grid-visit-all)
(:requirements :typing :strips)
(:types place - object)
(:predicates (connected ?x ?y - place) (at-robot ?x - place) (visited ?x - place))
(:action move
:parameters (?curpos ?nextpos - place)
:precondition (and (at-robot ?curpos) (connected ?curpos ?nextpos))
:effect (and (at-robot ?nextpos) (not (at-robot ?curpos)) (visited ?nextpos))))
"""


def grid(side: int, steps: int) -> Problem:
    def cell(x: int, y: int) -> str:
        return f"loc-x{x}-y{y}"

    lines = [f"(define (problem grid-{side})", "(:domain grid-visit-all)", "(:objects"]
    lines += [f"\t{cell(x, y)}" for x in range(side) for y in range(side)]
    lines += ["- place", ")", "(:init", f"\t(at-robot {cell(0, 0)})", f"\t(visited {cell(0, 0)})"]
    for x in range(side):
        for y in range(side):
            for dx, dy in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                if 0 <= x + dx < side and 0 <= y + dy < side:
                    lines.append(f"\t(connected {cell(x, y)} {cell(x + dx, y + dy)})")
    lines += [")", "(:goal", "(and"]
    lines += [f"\t(visited {cell(0, y)})" for y in range(steps + 1)]
    lines += [")", ")", ")"]
    plan = [f"(move {cell(0, y)} {cell(0, y + 1)})" for y in range(steps)]
    return Problem(f"grid-{side}", GRID_DOMAIN, "\n".join(lines) + "\n", "\n".join(plan) + "\n")


Clause = tuple[int, int, int]  # literals: +i is x_i, -i is not x_i (i from 1)


def random_3cnf(variables: int, ratio: float, seed: int) -> list[Clause]:
    """Random 3-CNF: round(ratio * variables) clauses of three distinct variables."""
    generator = random.Random(seed)
    clauses = []
    for _ in range(round(ratio * variables)):
        chosen = generator.sample(range(1, variables + 1), 3)
        clauses.append(tuple(v if generator.random() < 0.5 else -v for v in chosen))
    return clauses


def satisfiable(clauses: list[Clause], variables: int) -> bool:
    """Brute force over all assignments."""
    for bits in range(2 ** variables):
        value = [False] + [bool(bits >> i & 1) for i in range(variables)]
        if all(any(value[abs(x)] == (x > 0) for x in clause) for clause in clauses):
            return True
    return False


def sat_reduction(clauses: list[Clause], variables: int) -> Problem:
    """The appendix's plan: P, then X_i^T, eX_i, X_i^F per variable, then C_j^mu per literal."""
    ys = [f"(yx v{i} m{m})" for i in range(1, variables + 1) for m in (1, 2, 3)]
    ys += [f"(yc c{j} m{m})" for j in range(1, len(clauses) + 1) for m in (1, 2, 3)]
    objects = ([f"v{i}" for i in range(1, variables + 1)]
               + [f"c{j}" for j in range(1, len(clauses) + 1)] + ["m1", "m2", "m3"])
    domain = f"""(define (domain sat-reduction)
  (:requirements :strips :negative-preconditions)
  (:constants {' '.join(objects)})
  (:predicates (p) (z) (xt ?v) (xf ?v) (ex ?v) (c ?c) (yx ?v ?m) (yc ?c ?m))
  (:action start :parameters ()
    :precondition (p)
    :effect (and (z) (not (p)) {' '.join(f'(not {y})' for y in ys)}))
  (:action set-true :parameters (?v)
    :precondition (ex ?v) :effect (and (xt ?v) (yx ?v m1) (not (ex ?v))))
  (:action set-false :parameters (?v)
    :precondition (ex ?v) :effect (and (xf ?v) (yx ?v m2) (not (ex ?v))))
  (:action reset :parameters (?v)
    :precondition (z) :effect (and (ex ?v) (yx ?v m3)))
  (:action satisfy-by-true :parameters (?c ?v ?m)
    :precondition (xt ?v) :effect (and (c ?c) (yc ?c ?m)))
  (:action satisfy-by-false :parameters (?c ?v ?m)
    :precondition (xf ?v) :effect (and (c ?c) (yc ?c ?m))))
"""
    goal = ["(not (p))"] + [f"(c c{j})" for j in range(1, len(clauses) + 1)] + ys
    problem = f"""(define (problem sat) (:domain sat-reduction)
  (:init (p) {' '.join(f'(ex v{i})' for i in range(1, variables + 1))} {' '.join(ys)})
  (:goal (and {' '.join(goal)})))
"""
    plan = ["(start)"]
    for i in range(1, variables + 1):
        plan += [f"(set-true v{i})", f"(reset v{i})", f"(set-false v{i})"]
    for j, clause in enumerate(clauses, start=1):
        for m, literal in enumerate(clause, start=1):
            action = "satisfy-by-true" if literal > 0 else "satisfy-by-false"
            plan.append(f"({action} c{j} v{abs(literal)} m{m})")
    return Problem(f"sat-{variables}", domain, problem, "\n".join(plan) + "\n")


P_BEFORE_START = Fact(Atom("p"))


class OutOfTime(Exception):
    pass


def _valid(state: frozenset[Atom], steps: list[Step], goal: tuple[Fact, ...]) -> bool:
    for step in steps:
        if not step.applicable(state):
            return False
        state = step.apply(state)
    return all(f.holds_in(state) for f in goal)


def _deletions_reach(state: frozenset[Atom], steps: list[Step], goal: tuple[Fact, ...],
                     deadline: float) -> bool:
    if time.monotonic() > deadline:
        raise OutOfTime
    if _valid(state, steps, goal):
        return True
    return any(_deletions_reach(state, steps[:i] + steps[i + 1:], goal, deadline)
               for i in range(len(steps)))


def paper_demanders(task: Task, limit_seconds: float) -> set[tuple[Fact, int]]:
    """The paper tool's search for every fact before every step; OutOfTime past the limit."""
    deadline = time.monotonic() + limit_seconds
    found = set()
    for t, state in enumerate(task.states()[:-1]):
        for atom in task.atoms:
            fact = Fact(atom, atom in state)
            flipped = state ^ {atom}
            if _deletions_reach(flipped, list(task.steps[t + 1:]), task.goal, deadline):
                found.add((fact, t))
    return found


def dpll(clauses: list[Clause]) -> bool:
    """Satisfiability by DPLL with unit propagation, for formulas too big for brute force."""
    def simplify(formula: list[frozenset[int]], literal: int) -> list[frozenset[int]] | None:
        result = []
        for clause in formula:
            if literal in clause:
                continue
            reduced = clause - {-literal}
            if not reduced:
                return None
            result.append(reduced)
        return result

    def solve(formula: list[frozenset[int]]) -> bool:
        while True:
            unit = next((next(iter(c)) for c in formula if len(c) == 1), None)
            if unit is None:
                break
            reduced = simplify(formula, unit)
            if reduced is None:
                return False
            formula = reduced
        if not formula:
            return True
        # branch on the literal most frequent in the shortest clauses (MOMS): the first
        # literal of the first clause took over 7 minutes at 150 variables
        shortest = min(len(c) for c in formula)
        counts: dict[int, int] = {}
        for clause in formula:
            if len(clause) == shortest:
                for lit in clause:
                    counts[lit] = counts.get(lit, 0) + 1
        literal = max(sorted(counts), key=lambda lit: counts[lit] + counts.get(-lit, 0))
        for choice in (literal, -literal):
            reduced = simplify(formula, choice)
            if reduced is not None and solve(reduced):
                return True
        return False

    return solve([frozenset(c) for c in clauses])

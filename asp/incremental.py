"""clingo's command line with its incremental mode, for asp/plan.lp: the pip package's
`python -m clingo` has neither the built-in `#include <incmode>` nor embedded Python scripts,
so this runs clingo's own application (clingo_main: every clingo option, -V0, --out-atomf, -c)
with the incremental main loop of clingo's examples: ground base and check(0), solve with
query(0) true; then, until a model is found or the horizon passes `imax` (default 100),
release query(t-1), ground step(t) and check(t), and solve with query(t).

With action costs (cost/2 in the instance, lib/plan_cost.lp) each horizon's model is the
cheapest plan of that length, and the loop goes on: once a plan of cost B is found, a cheaper
one has at most (B-1)//c_min steps (c_min the least cost, when every action costs more than
0; else no bound but imax), so those horizons are solved with cheaper(t,B) grounded too, and
the last model printed is the cheapest plan (give `--opt-mode=opt -n0` so that clingo proves
each horizon's optimum).

    python asp/incremental.py asp/plan.lp instance.lp -V0 --out-atomf='%s.'

It exits 0 whatever the result, as `python -m clingo` does.

The front-end runs the same loop (src/aspexplain/solve/solver.py, incremental_plan).
"""

import sys

from clingo import Function, Number
from clingo.application import Application, clingo_main


class Incremental(Application):
    program_name = "clingo-incremental"

    def main(self, control, files):
        for name in files:
            control.load(name)
        if not files:
            control.load("-")
        imax = control.get_const("imax")
        limit = 100 if imax is None else imax.number
        parts = [("base", [])]
        best = None  # the cost of the cheapest plan so far (with costs)
        costs = None
        for t in range(limit + 1):
            if best is not None:
                positive = [c for c in costs if c > 0]
                if best <= 0 or (len(positive) == len(costs) and t > (best - 1) // min(positive)):
                    return  # no cheaper plan has t steps or more
            if t > 0:
                control.release_external(Function("query", [Number(t - 1)]))
                parts.append(("step", [Number(t)]))
            parts.append(("check", [Number(t)]))
            if best is not None:
                parts.append(("cheaper", [Number(t), Number(best)]))
            control.ground(parts)
            parts = []
            if costs is None:
                costs = [a.symbol.arguments[1].number
                         for a in control.symbolic_atoms.by_signature("cost", 2)]
            control.assign_external(Function("query", [Number(t)]), True)
            found = []
            result = control.solve(on_model=lambda m, seen=found: seen.append(
                m.cost[0] if m.cost else 0))
            if result.satisfiable:
                if not costs:
                    return  # without costs the first plan is the shortest
                best = found[-1]

if __name__ == "__main__":
    code = clingo_main(Incremental(), sys.argv[1:])
    # as `python -m clingo`: 0 whatever the result (clingo's 10 satisfiable, 20 unsatisfiable,
    # 30 exhausted); an error keeps its code
    sys.exit(0 if code in (10, 20, 30) else code)

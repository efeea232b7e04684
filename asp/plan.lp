%*! Root: a shortest plan (with action costs, the cheapest), for clingo's incremental mode:
base, step(t) and check(t) with the external query(t). The horizon grows one step at a time
from 0 until the goal holds at it, so the first plan found has the fewest steps. With cost/2
(lib/plan_cost.lp) each horizon's plan is the cheapest of its length, and the search goes on
to the longest horizon at which a cheaper one could be, grounding cheaper(t,b) there. Run it
with asp/incremental.py (clingo's own application with the incremental loop; `python -m
clingo` has no `<incmode>`), where `-c imax=N` stops after horizon N. The front-end runs the same programs with the same loop
(solve/solver.py, incremental_plan).
Reads:   a planning instance: init/1, goal/1, the actions as step/2 with their preconditions
         and effects, and cost/2 under a cost metric (the format of asp/README.md;
         `aspexplain plan --format facts` writes it).
Shows:   does(A,T)  action A is done at step T-1 (lib/plan_search.lp).
*%
#include "lib/input.lp".
#include "lib/plan_search.lp".
#include "lib/plan_formulas.lp".
#include "lib/plan_goal.lp".
#include "lib/plan_cost.lp".
#show.
#program step(t).
#show does(A,t) : does(A,t).

%*! The planner's action costs (asp/plan.lp), under `(:metric minimize (total-cost))`: a plan
of the horizon's steps costs the sum of its actions' costs, and the plan found at a horizon is
the cheapest of that many steps. A plan's cost cannot fall by a longer horizon's steps alone,
so the search (solve/solver.py, incremental_plan; asp/incremental.py) goes on past the first
horizon with a plan only as far as a cheaper plan could reach, and there asks for one cheaper
than the best found by cheaper(t,b). Without cost/2 (no metric) nothing is minimized.
Reads:   cost(A,C)        action A costs C, an integer >= 0 (the instance's costs, scaled by
                          a power of ten when some have decimals); does/2 (lib/plan_search.lp).
Defines: the #minimize of the plan's cost; in cheaper(t,b), that under query(t) the plan
         costs less than b.
*%
#defined cost/2.
#program step(t).
#minimize { C,A,t : does(A,t), cost(A,C) }.

#program cheaper(t,b).
:- query(t), #sum { C,A,T : does(A,T), cost(A,C) } >= b.

%*! The planner's goal test (asp/plan.lp): under the external query(T), which the search sets
true for the horizon T it solves, the goal holds in s_T.
Reads:   goal/1, goal_formula/1 (the instance), holds/2 (lib/plan_search.lp),
         true_node/2 (lib/plan_formulas.lp).
Defines: query(T)         the external: the horizon being solved is T.
*%
#program check(t).
#external query(t).
:- query(t), goal(pos(X)), not holds(X,t).
:- query(t), goal(neg(X)), holds(X,t).
:- query(t), goal_formula(N), not true_node(N,t).

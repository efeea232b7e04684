%*! The planner's formulas (asp/plan.lp): the value of every and/or node in each state s_T
of the search. check(T) is grounded for every horizon T, so each state's nodes are there
before the step that reads them. Nodes are numbered so that a node's parts come before it.
Reads:   atom/1, formula/2, part/2 (the instance), holds/2 (lib/plan_search.lp).
Defines: true_node(N,T)   node N holds in s_T.
         false_node(N,T)  `and` node N has a false part in s_T.
*%
#program check(t).
true_node(N,t) :- formula(N,or), part(N,pos(X)), holds(X,t).
true_node(N,t) :- formula(N,or), part(N,neg(X)), atom(X), not holds(X,t).
true_node(N,t) :- formula(N,or), part(N,M), formula(M,_), true_node(M,t).
false_node(N,t) :- formula(N,and), part(N,pos(X)), not holds(X,t).
false_node(N,t) :- formula(N,and), part(N,neg(X)), holds(X,t).
false_node(N,t) :- formula(N,and), part(N,M), formula(M,_), not true_node(M,t).
true_node(N,t) :- formula(N,and), not false_node(N,t).

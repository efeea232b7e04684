%*! Superfluous steps of a temporal plan: steps that some valid subset of the plan's steps,
kept whole and at their own times, leaves out (design-temporal.md 4). A subset keeps the
times, so it adds no simultaneity and no interference to check.
Reads:   step/2, happening/3, pre/2, pre_formula/2, invariant/2, inv_formula/2, during/2,
         goal/1, goal_formula/1, atom/1, length/1, lib/run.lp's run_holds/2 and
         lib/formulas.lp's fails/3.
Defines: in(J)           step J is in the subset (a choice).
         runs(K)         happening h_K runs: a snap of a step in the subset.
         followed(A)     the run follows every atom.
         superfluous(T)  step T is not in it (brave reasoning: some valid subset omits it).
*%
{ in(J) } :- step(J,_).
runs(K) :- in(J), happening(K,J,_).
:- runs(K), pre(F,K), not run_holds(F,K).
:- runs(K), pre_formula(X,K), fails(run,X,K).
:- in(J), invariant(F,J), during(J,K), not run_holds(F,K).
:- in(J), inv_formula(X,J), during(J,K), fails(run,X,K).
:- goal(F), length(M), not run_holds(F,M).
:- goal_formula(X), length(M), fails(run,X,M).
followed(A) :- atom(A).
superfluous(T) :- step(T,_), not in(T).

%*! Superfluous steps: steps that some valid subsequence of the whole plan leaves out.
Reads:   step/2, pre/2, goal/1, pre_formula/2, goal_formula/1, atom/1, length/1,
         lib/run.lp's run_holds/2 and lib/formulas.lp's fails/3.
Defines: in(J)           step J is in the subsequence (a choice); runs(J) for lib/run.lp.
         followed(A)     the run follows every atom.
         superfluous(T)  step T is not in it: brave reasoning gives every step that some valid
                         subsequence omits.
*%
{ in(J) } :- step(J,_).
runs(J) :- in(J).
:- in(J), pre(F,J), not run_holds(F,J).
:- goal(F), length(N), not run_holds(F,N).
:- in(J), pre_formula(X,J), fails(run,X,J).
:- goal_formula(X), length(N), fails(run,X,N).
followed(A) :- atom(A).
superfluous(T) :- step(T,_), not in(T).

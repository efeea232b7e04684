%*! Superfluous steps: steps that some valid subsequence of the whole plan leaves out.
Reads:   step/2, pre/2, goal/1, length/1, and lib/run.lp's run_holds/2.
Defines: in(J)           step J is in the subsequence (a choice).
         superfluous(T)  step T is not in it: brave reasoning gives every step that some valid
                         subsequence omits.
*%
{ in(J) } :- step(J,_).
:- in(J), pre(F,J), not run_holds(F,J).
:- goal(F), length(N), not run_holds(F,N).
superfluous(T) :- step(T,_), not in(T).

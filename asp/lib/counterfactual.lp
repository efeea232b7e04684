%*! DEMANDER (design 3) as a search: negate one candidate fact before its step, keep some
later steps, and require the kept steps to be applicable and to reach the goal.
Reads:   candidate/2 (lib/candidates.lp, or given by the front-end), step/2, pre/2, goal/1,
         pre_formula/2, goal_formula/1, atom/1, length/1, lib/run.lp's run_holds/2 and
         lib/formulas.lp's fails/3.
Defines: asked(T)       some candidate is about step T.
         start(T)       the step this answer set asks about (a choice), and then
         negate(F,T)    the one candidate of that step it tries (a choice).
                        negate(none,T) negates nothing: is step T droppable where it stands?
         kept(J)        step J, after the negated one, is in the shorter plan (a choice).
         in(J)          step J runs: the steps before T as planned, then the kept ones.
         runs(J), cand(F,T), negated(F,T)  in/1, candidate/2, negate/2 for lib/run.lp.
         followed(A)    the run follows every atom.
         demander(F,T)  the kept steps, run from s_T with F negated, reach the goal.
         droppable(T)   the kept steps reach the goal from s_T itself.
Each answer set is a witness for one candidate: brave reasoning (clingo --enum-mode=brave)
or one solve per candidate with negate(F,T) assumed decides them all. Step T itself never
runs, so a demander is a fact that made step T necessary.
The step is chosen first, then one of its candidates: with start(T) assumed, the choice among
the candidates of other steps is then not made at all, where one choice among all candidates
was propagated over all of them in every solve (termes p04, 7,406 candidates: 4.2 ms against
2.1 ms a solve, the median of twelve).
*%
asked(T) :- candidate(_,T).
{ start(T) : asked(T) } = 1.
{ negate(F,T) : candidate(F,T) } = 1 :- start(T).

before(S-1) :- start(S), S > 0.
before(J-1) :- before(J), J > 0.
after(S+1) :- start(S), step(S+1,_).
after(J+1) :- after(J), step(J+1,_).
{ kept(J) } :- after(J).
in(J) :- before(J).
in(J) :- kept(J).
% what lib/run.lp reads: the steps that run, and the negation at its step
runs(J) :- in(J).
cand(F,T) :- candidate(F,T).
negated(F,T) :- negate(F,T).

:- kept(J), pre(F,J), not run_holds(F,J).
:- goal(F), length(N), not run_holds(F,N).
:- kept(J), pre_formula(X,J), fails(run,X,J).
:- goal_formula(X), length(N), fails(run,X,N).
followed(A) :- atom(A).

demander(F,T) :- negate(F,T), F != none.
droppable(T) :- negate(none,T).

%*! DEMANDER over durative actions (design-temporal.md 4) as a search: negate one candidate
fact in the state the start of its step reads, keep some steps that start later (both snaps,
at their own times), always keep the ends of the steps already running, and require every
snap that runs after the negation to be applicable, every kept or running step's invariant
to hold in every state of its interval from the negated one on, and the goal.
Reads:   candidate/2 (about plan steps, as in lib/counterfactual.lp), step/2, happening/3,
         pre/2, pre_formula/2, invariant/2, inv_formula/2, during/2, goal/1,
         goal_formula/1, atom/1, length/1, lib/run.lp's run_holds/2, lib/formulas.lp's
         fails/3.
Defines: start(J), negate(F,J)  the step asked about and the fact negated (choices), as in
                       lib/counterfactual.lp; negate(none,J): is step J droppable there?
         at(S)         h_S is the start of that step (the state s_S is negated).
         later(I)      step I starts after h_S: it may be kept.
         running(I)    step I started before h_S and ends after it: its end always runs.
         kept(I)       step I is kept (a choice); in(I) the kept steps (lib/fewest_steps.lp).
         runs(K)       happening h_K runs: all before h_S, then the kept and running ones.
         cand(F,S), negated(F,S)  the candidates and the negation at h_S, for lib/run.lp.
         demander(F,J), droppable(J)  as in lib/counterfactual.lp.
Step J itself never runs (neither snap). With no durative step this is lib/counterfactual.lp.
*%
asked(J) :- candidate(_,J).
{ start(J) : asked(J) } = 1.
{ negate(F,J) : candidate(F,J) } = 1 :- start(J).

first_snap(J,K) :- happening(K,J,start).
first_snap(J,K) :- happening(K,J,at).
at(S) :- start(J), first_snap(J,S).
cand(F,S) :- candidate(F,J), first_snap(J,S).
negated(F,S) :- negate(F,J), first_snap(J,S).

later(I) :- at(S), first_snap(I,K), K > S.
running(I) :- at(S), happening(KS,I,start), happening(KE,I,end), KS < S, S < KE.
{ kept(I) } :- later(I).
in(I) :- kept(I).
active(I) :- kept(I).
active(I) :- running(I).

runs(K) :- at(S), happening(K,_,_), K < S.
runs(K) :- kept(I), happening(K,I,_).
runs(K) :- running(I), happening(K,I,end).

:- runs(K), at(S), K > S, pre(F,K), not run_holds(F,K).
:- runs(K), at(S), K > S, pre_formula(X,K), fails(run,X,K).
:- active(I), invariant(F,I), during(I,K), at(S), K >= S, not run_holds(F,K).
:- active(I), inv_formula(X,I), during(I,K), at(S), K >= S, fails(run,X,K).
:- goal(F), length(M), not run_holds(F,M).
:- goal_formula(X), length(M), fails(run,X,M).
followed(A) :- atom(A).

demander(F,J) :- negate(F,J), F != none.
droppable(J) :- negate(none,J).

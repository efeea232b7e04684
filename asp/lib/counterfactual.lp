%*! DEMANDER (design 3) as a search: negate one fact before one step, keep some later steps.
Reads:   holds/2, step/2, time/1, length/1, complement/2, makes/2, pre/2, goal/1.
Defines: candidate(F,T)  F holds before step T: a question "does F demand step T?".
                         candidate(none,T) asks whether the later steps reach the goal
                         from s_T with nothing negated: step T is droppable where it stands.
         negate(F,T)     the one candidate this answer set tries (a choice).
         kept(T)         step T, after the negated one, is in the shorter plan (a choice).
         cf(F,T)         F holds before step T in the counterfactual run.
         demander(F,T)   the kept steps, run from s_T with F negated, reach the goal.
         droppable(T)    the kept steps reach the goal from s_T itself.
Each answer set is a witness for one demander: brave reasoning over all answer sets (clingo
--enum-mode=brave) or one solve per candidate with negate(F,T) assumed gives all demanders.
Step T itself is never kept, so a demander is a fact that made step T necessary.
*%
candidate(F,T) :- holds(F,T), step(T,_).
candidate(none,T) :- step(T,_).
{ negate(F,T) : candidate(F,T) } = 1.
start(T) :- negate(_,T).

later(T+1) :- start(T), step(T+1,_).
later(T+1) :- later(T), step(T+1,_).
{ kept(T) } :- later(T).

cf(F,T) :- start(T), holds(F,T), not negate(F,T).
cf(G,T) :- negate(F,T), complement(F,G).
cf(F,T+1) :- cf(F,T), time(T+1), not kept(T).
cf(F,T+1) :- kept(T), makes(F,T).
cf(F,T+1) :- cf(F,T), kept(T), complement(F,G), not makes(G,T).

:- kept(T), pre(F,T), not cf(F,T).
:- goal(F), length(N), not cf(F,N).

demander(F,T) :- negate(F,T), F != none.
droppable(T) :- negate(none,T).

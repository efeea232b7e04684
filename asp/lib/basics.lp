%*! Literals, time points and what each step makes true.
Reads:   atom/1, add/2, del/2, cond_add/3, cond_del/3, and fired/2 (the conditional
         effects that fire in the plan's run: lib/plan_run.lp or lib/states.lp).
Defines: complement(F,G)  G is the negation of fact F.
         makes(F,T)       fact F holds after step T whatever held before, in the plan's run
                          (effects are applied deletes first, then adds).
The only place the plan's effects are read for the relations (the runs of lib/run.lp read
add/2 and del/2, and lib/conditions.lp the conditional ones, themselves).
*%
complement(pos(A),neg(A)) :- atom(A).
complement(neg(A),pos(A)) :- atom(A).
makes(pos(A),T) :- add(A,T).
makes(neg(A),T) :- del(A,T), not add(A,T), not fired_add(A,T).
fired_add(A,T) :- fired(E,T), cond_add(E,A,T).
makes(pos(A),T) :- fired_add(A,T).
makes(neg(A),T) :- fired(E,T), cond_del(E,A,T), not add(A,T), not fired_add(A,T).
#defined fired/2.

%*! The states s_0..s_n of the plan as given (design 2).
Reads:   init/1, atom/1, step/2, cond/2, complement/2, makes/2, lib/formulas.lp's
         cond_fails/3 and reads_fact/3.
Defines: holds(F,T)  fact F holds in s_T, the state step T reads (T = N: the goal's state).
         fired(E,T)  step T's conditional effect E fires in the plan's run (context `plan`
                     of lib/formulas.lp).
*%
ask_effects(plan,T) :- cond(_,T).
value(plan,F,T) :- reads_fact(plan,F,T), holds(F,T).
fired(E,T) :- cond(E,T), not cond_fails(plan,E,T).
holds(pos(A),0) :- init(A).
holds(neg(A),0) :- atom(A), not init(A).
holds(F,T+1) :- makes(F,T).
holds(F,T+1) :- holds(F,T), step(T,_), complement(F,G), not makes(G,T).

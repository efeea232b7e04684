%*! The states s_0..s_n of the plan as given (design 2).
Reads:   init/1, atom/1, step/2, complement/2, makes/2.
Defines: holds(F,T)  fact F holds in s_T, the state step T reads (T = N: the goal's state).
*%
holds(pos(A),0) :- init(A).
holds(neg(A),0) :- atom(A), not init(A).
holds(F,T+1) :- makes(F,T).
holds(F,T+1) :- holds(F,T), step(T,_), complement(F,G), not makes(G,T).

%*! The states s_0..s_M of a temporal plan's run over its happenings (design-temporal.md 2).
Reads:   init/1, atom/1, happening/3, complement/2, makes/2 (lib/basics.lp, by happening).
Defines: holds(F,K)  fact F holds in s_K, the state h_K reads (K = M: the goal's state).
*%
holds(pos(A),0) :- init(A).
holds(neg(A),0) :- atom(A), not init(A).
holds(F,K+1) :- makes(F,K).
holds(F,K+1) :- holds(F,K), happening(K,_,_), complement(F,G), not makes(G,K).

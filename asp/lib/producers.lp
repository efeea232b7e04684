%*! PRODUCER (design 3), for the facts whose producers are asked for.
Reads:   need/2, makes/2, complement/2, init/1, atom/1.
Defines: producer(P,F,T)  P (a step, or init) produced F for consumer time T, and no step
                          between P and T made F false. Re-producing a true fact adds a
                          producer (overdetermination), so a fact can have several.
         initially(F)     F holds in s_0.
*%
initially(pos(A)) :- init(A).
initially(neg(A)) :- atom(A), not init(A).
falsified(F,J) :- makes(G,J), complement(F,G).
last_false(F,T,L) :- need(F,T), L = #max { J : falsified(F,J), J < T }.
producer(J,F,T) :- need(F,T), last_false(F,T,L), makes(F,J), L < J, J < T.
producer(init,F,T) :- need(F,T), last_false(F,T,#inf), initially(F).

%*! PRODUCER (design 3): who made a fact true for the consumer reading it at time T.
Reads:   holds/2, step/2, complement/2, makes/2.
Defines: producer(P,F,T)  P (a step number, or init) produced F and nothing between P and T
                          made F false. Re-producing a true fact adds a producer
                          (overdetermination), so a fact can have several.
*%
producer(init,F,0) :- holds(F,0).
producer(J,F,J+1) :- makes(F,J).
producer(P,F,T+1) :- producer(P,F,T), step(T,_), complement(F,G), not makes(G,T).

%*! PRODUCER (design 3) one atom per producer: the windows of lib/producers.lp spelled out.
Reads:   window/3, from_init/2, makes/2.
Defines: producer(P,F,T)  P (a step, or init) produced F for consumer time T, and no step
                          between P and T made F false. Re-producing a true fact adds a
                          producer (overdetermination), so a fact can have several.
This is what a person reads on the command line (links.lp). It grows with producers times
consumers, so the front-end reads the windows instead (link_windows.lp).
*%
producer(J,F,T) :- window(F,T,L), makes(F,J), L < J, J < T.
producer(init,F,T) :- from_init(F,T).

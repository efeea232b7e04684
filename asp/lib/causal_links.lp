%*! Causal links, the standard approach (design 3): the nearest producer of each consumed fact.
Reads:   pre/2, goal/1, length/1, producer/3.
Defines: consumes(F,T)       step T has precondition F, or F is a goal fact and T = N.
         causal_link(P,F,T)  P is the nearest producer of F for consumer T.
*%
consumes(F,T) :- pre(F,T).
consumes(F,N) :- goal(F), length(N).
nearer(init,F,T) :- producer(init,F,T), producer(J,F,T), J != init.
nearer(I,F,T) :- producer(I,F,T), producer(J,F,T), I != init, J != init, I < J.
causal_link(P,F,T) :- consumes(F,T), producer(P,F,T), not nearer(P,F,T).

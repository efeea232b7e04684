%*! Causal links, the standard approach (design 3): the nearest producer of each consumed fact.
Reads:   pre/2, goal/1, length/1, makes/2, window/3, from_init/2.
Defines: consumes(F,T)       step T has precondition F, or F is a goal fact and T = N.
         causal_link(P,F,T)  P is the nearest producer of F for consumer T: the latest step
                             in the window, or init when no step produced F.
*%
consumes(F,T) :- pre(F,T).
consumes(F,N) :- goal(F), length(N).
nearest(F,T,J) :- consumes(F,T), window(F,T,L), J = #max { P : makes(F,P), L < P, P < T }.
causal_link(J,F,T) :- nearest(F,T,J), J != #inf.
causal_link(init,F,T) :- nearest(F,T,#inf), from_init(F,T).

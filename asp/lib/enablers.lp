%*! Proper enablers, E-links and D-links (design 3), given the demanders.
Reads:   consumes/2, producer/3, demander/2 (from the demander search).
Defines: need(F,T)      producers are needed for F at T: it is consumed, or a demander.
         enabler(F,T)   F is a precondition of step T (or a goal fact, T = N), not a demander.
         e_link(P,F,T)  P produced F, which enables consumer T.
         d_link(P,F,T)  P produced F, which demands step T (F need not be a precondition).
*%
need(F,T) :- consumes(F,T).
need(F,T) :- demander(F,T).
enabler(F,T) :- consumes(F,T), not demander(F,T).
e_link(P,F,T) :- producer(P,F,T), enabler(F,T).
d_link(P,F,T) :- producer(P,F,T), demander(F,T).

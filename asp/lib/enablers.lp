%*! Proper enablers (design 3), given the demanders, and which facts need producers.
Reads:   consumes/2, demander/2 (from the demander search).
Defines: need(F,T)      producers are needed for F at T: it is consumed, or a demander.
         enabler(F,T)   F is a precondition of step T (or a goal fact, T = N), not a demander.
*%
need(F,T) :- consumes(F,T).
need(F,T) :- demander(F,T).
enabler(F,T) :- consumes(F,T), not demander(F,T).

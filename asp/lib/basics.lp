%*! Literals, time points and what each step makes true.
Reads:   atom/1, add/2, del/2.
Defines: complement(F,G)  G is the negation of fact F.
         makes(F,T)       fact F holds after step T whatever held before (effects are
                          applied deletes first, then adds).
The only place effects are read: conditional effects would change makes/2, not its users.
*%
complement(pos(A),neg(A)) :- atom(A).
complement(neg(A),pos(A)) :- atom(A).
makes(pos(A),T) :- add(A,T).
makes(neg(A),T) :- del(A,T), not add(A,T).

%*! Every question the demander search can be asked: each fact that holds before each step.
Reads:   holds/2, step/2.
Defines: candidate(F,T)  does F, holding before step T, demand step T?
         candidate(none,T)  is step T droppable where it stands?
The front-end asks only the candidates its sound shortcuts leave open, as facts instead.
*%
candidate(F,T) :- holds(F,T), step(T,_).
candidate(none,T) :- step(T,_).

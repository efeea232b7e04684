%*! Every fact before every step's start, for temporal_demanders.lp (dense: small plans).
Reads:   holds/2 (lib/temporal_states.lp), happening/3.
Defines: candidate(F,J)     does F, holding when step J starts, demand step J?
         candidate(none,J)  is step J droppable where it stands?
*%
candidate(F,J) :- holds(F,K), happening(K,J,start).
candidate(F,J) :- holds(F,K), happening(K,J,at).
candidate(none,J) :- step(J,_).

%*! PRODUCER (design 3) as windows, for the facts whose producers are asked for.
Reads:   need/2, makes/2, complement/2, init/1, atom/1, and lib/order.lp's last_before/3.
Defines: initially(F)      F holds in s_0.
         window(F,T,L)     the producers of F for consumer time T are the steps J with
                           makes(F,J) and L < J < T: L is the last step before T that makes F
                           false (#inf: none does).
         from_init(F,T)    init is a producer of F for T too: F held in s_0, and no step
                           before T made it false.
One atom per (fact, consumer), however many steps re-produce the fact: a fact re-produced by
n steps for n consumers has n windows, not n*n producers (lib/producer_list.lp lists those).
*%
initially(pos(A)) :- init(A).
initially(neg(A)) :- atom(A), not init(A).
falsified(F,J) :- makes(G,J), complement(F,G).
element(falsified(F),J) :- falsified(F,J), need(F,_).
query(falsified(F),T) :- need(F,T).
window(F,T,L) :- need(F,T), last_before(falsified(F),T,L).
from_init(F,T) :- window(F,T,#inf), initially(F).

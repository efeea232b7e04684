%*! Producers, causal links, E-links and D-links of a temporal plan (design-temporal.md 4).
Reads:   happening/3, read_point/2, pre/2, invariant/2, goal/1, length/1, init/1, atom/1,
         makes/2 and complement/2 (lib/basics.lp, by happening), demander/2 (the demanders,
         as facts), and support(F,C): what a consumer's formulas use in the plan's run
         (written by the front-end for plans with formulas; none for literals alone).
Defines: consumer(C,K)    consumer C reads state s_K: c(J,start), c(J,end), c(J,at) (an
                          instantaneous step), c(J,all) (an invariant, at its read point),
                          and goal (s_M).
         uses(F,C)        consumer C uses fact F: its literals, and support/2.
         need(F,C)        producers are needed for F at C: used there, or a demander of the
                          step whose start C is.
         producer(P,F,C)  P is init or a happening h_K before C's state that makes F, with no
                          happening between them making F false.
         causal_link(P,F,C)  the nearest producer of a used fact (the latest; init last).
         e_link(P,F,C), d_link(P,F,J)  the links: a demander of step J gives D-links to J,
                          every other used fact E-links to its consumer.
*%
consumer(c(J,S),K) :- happening(K,J,S), S != end.
consumer(c(J,end),K) :- happening(K,J,end).
consumer(c(J,all),K) :- read_point(J,K).
consumer(goal,M) :- length(M).
uses(F,c(J,S)) :- pre(F,K), happening(K,J,S).
uses(F,c(J,all)) :- invariant(F,J).
uses(F,goal) :- goal(F).
uses(F,C) :- support(F,C).
starts(J,c(J,start)) :- happening(_,J,start).
starts(J,c(J,at)) :- happening(_,J,at).
need(F,C) :- uses(F,C).
need(F,C) :- demander(F,J), starts(J,C).

initially(pos(A)) :- init(A).
initially(neg(A)) :- atom(A), not init(A).
falsified(F,K) :- makes(G,K), complement(F,G).
last_false(F,C,L) :- need(F,C), consumer(C,R), L = #max { K : falsified(F,K), K < R }.
producer(init,F,C) :- last_false(F,C,#inf), initially(F).
producer(K,F,C) :- last_false(F,C,L), consumer(C,R), makes(F,K), L < K, K < R.
nearest(F,C,K) :- uses(F,C), K = #max { J : producer(J,F,C), J != init }, K != #inf.
causal_link(K,F,C) :- nearest(F,C,K).
causal_link(init,F,C) :- uses(F,C), producer(init,F,C), not nearest(F,C,_).

demanded(F,C) :- demander(F,J), starts(J,C).
e_link(P,F,C) :- producer(P,F,C), uses(F,C), not demanded(F,C).
d_link(P,F,J) :- producer(P,F,C), demander(F,J), starts(J,C).
#defined support/2.
#defined demander/2.

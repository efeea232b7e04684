%*! Formulas (design-adl.md): and/or trees over facts, in negation normal form, evaluated in a
context C: `run` (a run of lib/run.lp) or `plan` (the plan's states, lib/states.lp).
Reads:   formula/2, part/2, cond_pre/3, cond_formula/3 (the instance),
         ask(C,N,T)        node N is read by consumer T in context C,
         ask_effects(C,T)  the conditions of step T's conditional effects are read in C,
         value(C,F,T)      fact F holds for consumer T in C (asked for by reads_fact/3).
Defines: fact_part(N,F), node_part(N,M)  the parts of node N that are facts, and nodes.
         asked(C,N,T)      node N is evaluated for T in C: asked, or a part of one that is.
         asked_fact(C,N,F,T), asked_node(C,N,M,T)  the fact and node parts of asked nodes:
                           every rule below joins through these, with T bound, never
                           through a node's parts alone (nodes are shared by consumers, so
                           a join from value/3 to fact_part/2 visits every consumer of a
                           fact: quadratic in the plan's length).
         asked_and(C,N,T), asked_or(C,N,T)  asked(C,N,T) by the node's kind.
         reads_fact(C,F,T) C must say whether fact F holds for T.
         satisfied(C,N,T)  `or` node N has a true part for T in C.
         fails(C,N,T)      node N is false for T in C: an `and` with a false part, an `or`
                           with no true part.
         cond_fails(C,E,T) the condition of step T's conditional effect E is false in C.
The trees have no constants left in them: the front-end propagated true and false away.
*%
fact_part(N,pos(A)) :- part(N,pos(A)).
fact_part(N,neg(A)) :- part(N,neg(A)).
node_part(N,M) :- part(N,M), formula(M,_).

ask(C,N,T) :- ask_effects(C,T), cond_formula(_,N,T).
asked(C,N,T) :- ask(C,N,T).
asked(C,M,T) :- asked(C,N,T), node_part(N,M).
asked_fact(C,N,F,T) :- asked(C,N,T), fact_part(N,F).
asked_node(C,N,M,T) :- asked(C,N,T), node_part(N,M).
asked_and(C,N,T) :- asked(C,N,T), formula(N,and).
asked_or(C,N,T) :- asked(C,N,T), formula(N,or).
reads_fact(C,F,T) :- asked_fact(C,_,F,T).
reads_fact(C,F,T) :- ask_effects(C,T), cond_pre(_,F,T).

fails(C,N,T) :- asked_fact(C,N,F,T), asked_and(C,N,T), not value(C,F,T).
fails(C,N,T) :- asked_node(C,N,M,T), asked_and(C,N,T), fails(C,M,T).
satisfied(C,N,T) :- asked_fact(C,N,F,T), asked_or(C,N,T), value(C,F,T).
satisfied(C,N,T) :- asked_node(C,N,M,T), asked_or(C,N,T), not fails(C,M,T).
fails(C,N,T) :- asked_or(C,N,T), not satisfied(C,N,T).

cond_fails(C,E,T) :- ask_effects(C,T), cond_pre(E,F,T), not value(C,F,T).
cond_fails(C,E,T) :- ask_effects(C,T), cond_formula(E,N,T), fails(C,N,T).

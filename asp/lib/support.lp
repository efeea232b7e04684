%*! The support of a formula (design-adl.md section 3): the facts a consumer uses, in the
plan's run (lib/plan_run.lp, context `plan`).
Reads:   pre_formula/2, goal_formula/1, cond_pre/3, cond_formula/3, formula/2, length/1,
         fired/2 (lib/plan_run.lp), and lib/formulas.lp's fact_part/2, node_part/2, value/3 and fails/3.
Defines: used(X,T)      fact or node X is in the support that consumer T uses: its
                        precondition formulas, the goal's, and the conditions of the
                        effects that fired; every part of an `and`, every true part of an
                        `or` (all of them, whatever their order).
         uses(F,T)      consumer T uses fact F through a formula or a fired condition
                        (lib/causal_links.lp makes it a consumes/2).
*%
used(N,T) :- pre_formula(N,T).
used(N,L) :- goal_formula(N), length(L).
used(N,T) :- cond_formula(E,N,T), fired(E,T).
used(F,T) :- cond_pre(E,F,T), fired(E,T).
used(X,T) :- used(N,T), formula(N,and), part(N,X).
used(F,T) :- used(N,T), formula(N,or), fact_part(N,F), value(plan,F,T).
used(M,T) :- used(N,T), formula(N,or), node_part(N,M), not fails(plan,M,T).
uses(pos(A),T) :- used(pos(A),T).
uses(neg(A),T) :- used(neg(A),T).

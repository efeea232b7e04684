%*! The support of a formula (design-adl.md section 3): the facts a consumer uses, in the
plan's run (lib/plan_run.lp, context `plan`).
Reads:   pre_formula/2, goal_formula/1, cond_pre/3, cond_formula/3, formula/2, length/1,
         fired/2 (lib/plan_run.lp), and lib/formulas.lp's asked_fact/4, asked_node/4,
         asked_or/3, value/3 and fails/3 (joined with T bound, as lib/formulas.lp says why).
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
used(F,T) :- used(N,T), asked_fact(plan,N,F,T), asked_or(plan,N,T), value(plan,F,T).
used(M,T) :- used(N,T), asked_node(plan,N,M,T), asked_or(plan,N,T), not fails(plan,M,T).
uses(pos(A),T) :- used(pos(A),T).
uses(neg(A),T) :- used(neg(A),T).

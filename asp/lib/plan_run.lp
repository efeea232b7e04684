%*! The plan's own run (design-adl.md section 2) for the facts formulas and conditions read:
context `plan` of lib/formulas.lp, for the links. Every step runs and nothing is negated, so
an atom is read after the last step before the consumer that may write it. This does not use
lib/order.lp: the links' windows do, and the effects that fire here decide makes/2, so sharing
it would make the links' program one recursive component. A STRIPS instance reads nothing
here.
Reads:   step/2, init/1, add/2, del/2, cond/2, cond_add/3, cond_del/3, pre_formula/2,
         goal_formula/1, length/1, and lib/formulas.lp's reads_fact/3 and cond_fails/3.
Defines: fired(E,T)        step T's conditional effect E fires in the plan's run (lib/basics.lp
                           turns the fired effects into makes/2).
         may_write(A,J)    step J has an effect on A, conditional or not.
         plan_read(A,T,J)  consumer T reads A as step J left it (#inf: as in s_0).
         plan_true(A,J)    A is true after step J (#inf: in s_0) in the plan's run.
*%
ask(plan,N,T) :- pre_formula(N,T).
ask(plan,N,L) :- goal_formula(N), length(L).
ask_effects(plan,T) :- cond(_,T).
fired(E,T) :- cond(E,T), not cond_fails(plan,E,T).

plan_reads(A,T) :- reads_fact(plan,pos(A),T).
plan_reads(A,T) :- reads_fact(plan,neg(A),T).
followed(A) :- plan_reads(A,_).
may_write(A,J) :- followed(A), add(A,J).
may_write(A,J) :- followed(A), del(A,J).
may_write(A,J) :- followed(A), cond_add(_,A,J).
may_write(A,J) :- followed(A), cond_del(_,A,J).
plan_read(A,T,J) :- plan_reads(A,T), J = #max { K : may_write(A,K), K < T }.
plan_prev(A,J,P) :- may_write(A,J), P = #max { K : may_write(A,K), K < J }.

writes_now(A,J) :- may_write(A,J), add(A,J).
writes_now(A,J) :- may_write(A,J), del(A,J).
writes_now(A,J) :- may_write(A,J), fired(E,J), cond_add(E,A,J).
writes_now(A,J) :- may_write(A,J), fired(E,J), cond_del(E,A,J).
plan_true(A,#inf) :- followed(A), init(A).
plan_true(A,J) :- may_write(A,J), add(A,J).
plan_true(A,J) :- may_write(A,J), fired(E,J), cond_add(E,A,J).
plan_true(A,J) :- may_write(A,J), not writes_now(A,J), plan_prev(A,J,P), plan_true(A,P).

value(plan,pos(A),T) :- reads_fact(plan,pos(A),T), plan_read(A,T,J), plan_true(A,J).
value(plan,neg(A),T) :- reads_fact(plan,neg(A),T), plan_read(A,T,J), not plan_true(A,J).

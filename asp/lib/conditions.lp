%*! Formulas and conditional effects in a run of lib/run.lp (design-adl.md section 2): the
conditions are read in the state the step is applied to, in this run.
Reads:   pre_formula/2, goal_formula/1, cond/2, cond_pre/3, cond_add/3, cond_del/3,
         length/1, runs/1, followed/1, lib/run.lp's run_holds/2 and flipped/2,
         lib/formulas.lp's fails/3, cond_fails/3, reads_fact/3, fact_part/2 and node_part/2.
Defines: fires(E,T)  step T runs and the condition of its conditional effect E holds.
         For lib/run.lp: the atoms conditions and formulas read (reads/2), and the points,
         writes/2 and true/2 of the conditional effects. Context `run` of lib/formulas.lp.
         own_point(A)  the condition of some conditional effect reads atom A, so a
                       negation of A is a point of its own (lib/run.lp says why).
*%
ask(run,N,T) :- pre_formula(N,T).
ask(run,N,L) :- goal_formula(N), length(L).
ask_effects(run,T) :- cond(_,T).
reads(A,T) :- reads_fact(run,pos(A),T), followed(A).
reads(A,T) :- reads_fact(run,neg(A),T), followed(A).
value(run,F,T) :- reads_fact(run,F,T), run_holds(F,T).

fires(E,T) :- cond(E,T), runs(T), not cond_fails(run,E,T).
point(A,2*T+1) :- cond_add(_,A,T), followed(A).
point(A,2*T+1) :- cond_del(_,A,T), followed(A).
writes(A,T) :- fires(E,T), cond_add(E,A,T).
writes(A,T) :- fires(E,T), cond_del(E,A,T).
true(A,2*T+1) :- point(A,2*T+1), fires(E,T), cond_add(E,A,T), not flipped(A,2*T+1).

cond_node(N) :- cond_formula(_,N,_).
cond_node(M) :- cond_node(N), node_part(N,M).
own_point(A) :- cond_pre(_,pos(A),_).
own_point(A) :- cond_pre(_,neg(A),_).
own_point(A) :- cond_node(N), fact_part(N,pos(A)).
own_point(A) :- cond_node(N), fact_part(N,neg(A)).

%*! The planner's steps (asp/plan.lp): one action a step, applied with the explanation's run
semantics (lib/run.lp, design-adl.md): preconditions and conditions read the state before
the step, conditional effects fire by it, deletes apply before adds (an atom both deleted and
added ends true), and every other atom keeps its value. Time T is state s_T; the action done
at step T-1 (counted from 0, as plan files are) leads from s_(T-1) to s_T.
Reads:   init/1, and the ground actions of a planning instance (`aspexplain plan --format
         facts`): step(A,L) action A with label L, pre/2, pre_formula/2, add/2, del/2, cond/2,
         cond_pre/3, cond_formula/3, cond_add/3, cond_del/3; true_node/2 (lib/plan_formulas.lp).
Defines: holds(X,T)       atom X is true in s_T.
         does(A,T)        action A is done at step T-1, for T = 1..horizon.
         fires(E,A,T)     conditional effect E of action A fires at step T-1.
         cond_fails(E,A,T) the condition of effect E of A is false in s_(T-1).
         deleted(X,T)     the action done at step T-1 deletes X.
*%
#program base.
holds(X,0) :- init(X).

#program step(t).
1 { does(A,t) : step(A,_) } 1.
:- does(A,t), pre(pos(X),A), not holds(X,t-1).
:- does(A,t), pre(neg(X),A), holds(X,t-1).
:- does(A,t), pre_formula(N,A), not true_node(N,t-1).

cond_fails(E,A,t) :- does(A,t), cond_pre(E,pos(X),A), not holds(X,t-1).
cond_fails(E,A,t) :- does(A,t), cond_pre(E,neg(X),A), holds(X,t-1).
cond_fails(E,A,t) :- does(A,t), cond_formula(E,N,A), not true_node(N,t-1).
fires(E,A,t) :- does(A,t), cond(E,A), not cond_fails(E,A,t).

deleted(X,t) :- does(A,t), del(X,A).
deleted(X,t) :- fires(E,A,t), cond_del(E,X,A).
holds(X,t) :- does(A,t), add(X,A).
holds(X,t) :- fires(E,A,t), cond_add(E,X,A).
holds(X,t) :- holds(X,t-1), not deleted(X,t).

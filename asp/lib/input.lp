%*! Instance predicates, written by `aspexplain facts` (see asp/README.md).
  length(N)      the plan has N steps, numbered 0..N-1; time N is the goal.
  step(T,L)      step T of the plan; L is its label, e.g. "(Serve coke)".
  atom(A)        A is in the fact universe; A is a string such as "(inFridge coke)".
  init(A)        A is true initially (closed world: every other atom is false).
  goal(F)        F is a goal fact: pos(A) or neg(A).
  pre(F,T)       F is a precondition of step T.
  add(A,T)       step T adds A.
  del(A,T)       step T deletes A (an atom both added and deleted ends true).
Beyond STRIPS (design-adl.md; written only for such plans):
  formula(N,K)   node N is an `and` or an `or` (K) of its parts, a formula in negation
                 normal form with no constants in it.
  part(N,X)      X is a part of node N: a fact pos(A)/neg(A), or a node number.
  pre_formula(N,T)  node N is a conjunct of step T's precondition (beside its pre/2).
  goal_formula(N)   node N is a conjunct of the goal (beside goal/1).
  cond(E,T)      step T has conditional effect E (numbered 0.. within the step).
  cond_pre(E,F,T), cond_formula(E,N,T)  a fact, or a node, is a conjunct of E's condition.
  cond_add(E,A,T), cond_del(E,A,T)      E adds, or deletes, A when it fires.
*%
#defined length/1.
#defined step/2.
#defined atom/1.
#defined init/1.
#defined goal/1.
#defined pre/2.
#defined add/2.
#defined del/2.
#defined formula/2.
#defined part/2.
#defined pre_formula/2.
#defined goal_formula/1.
#defined cond/2.
#defined cond_pre/3.
#defined cond_formula/3.
#defined cond_add/3.
#defined cond_del/3.

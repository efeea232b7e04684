%*! Instance predicates, written by `aspexplain facts` (see asp/README.md).
  length(N)      the plan has N steps, numbered 0..N-1; time N is the goal.
  step(T,L)      step T of the plan; L is its label, e.g. "(Serve coke)".
  atom(A)        A is in the fact universe; A is a string such as "(inFridge coke)".
  init(A)        A is true initially (closed world: every other atom is false).
  goal(F)        F is a goal fact: pos(A) or neg(A).
  pre(F,T)       F is a precondition of step T.
  add(A,T)       step T adds A.
  del(A,T)       step T deletes A (an atom both added and deleted ends true).
Reserved for conditional effects (not written yet): cond(E,T), cond_pre(E,F,T),
cond_add(E,A,T), cond_del(E,A,T) for effect E of step T.
*%
#defined length/1.
#defined step/2.
#defined atom/1.
#defined init/1.
#defined goal/1.
#defined pre/2.
#defined add/2.
#defined del/2.

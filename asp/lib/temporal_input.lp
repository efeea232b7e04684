%*! Instance predicates of a temporal plan (design-temporal.md), written by `aspexplain facts`
beside those of lib/input.lp (see asp/README.md). The happenings h_0..h_{M-1} take the place
of the steps as the points of time: pre/2, pre_formula/2, add/2 and del/2 are keyed by
happening, and length(M) counts the happenings; s_K is the state h_K reads (s_M the goal's).
  step(J,L)          step J of the plan (the J-th line), L its label.
  happening(K,J,S)   h_K is snap S of step J: start, end, or at (an instantaneous step).
  invariant(F,J)     fact F must hold throughout durative step J (over all).
  inv_formula(N,J)   node N (lib/input.lp's formula/2) too.
  during(J,K)        state s_K is in step J's invariant interval.
  read_point(J,K)    s_K is the first of them: where links read the invariant.
*%
#defined happening/3.
#defined invariant/2.
#defined inv_formula/2.
#defined during/2.
#defined read_point/2.

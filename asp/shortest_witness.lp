%*! Root: a witness with the fewest kept steps, for the one question given as a candidate/2
fact (with several, the optimum is over all of them: the front-end assumes one negate(F,T)
per solve instead).
Run:  clingo asp/shortest_witness.lp INSTANCE QUESTION
Shows: negate(F,T), kept(J).
*%
#include "witness.lp".
#include "lib/fewest_steps.lp".

%*! Root, temporal plans: temporal_witness.lp with the fewest kept steps, for one question.
Run:  clingo asp/temporal_shortest_witness.lp INSTANCE QUESTION
Shows: negate(F,J), kept(I).
*%
#include "temporal_witness.lp".
#include "lib/fewest_steps.lp".

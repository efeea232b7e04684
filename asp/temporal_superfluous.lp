%*! Root, temporal plans: the superfluous steps, as the brave consequences of choosing a valid
subset of the steps, kept whole at their own times.
Run:  clingo asp/temporal_superfluous.lp INSTANCE --enum-mode=brave
Shows: superfluous(T).
*%
#include "lib/input.lp".
#include "lib/temporal_input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/run.lp".
#include "lib/invariants.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/temporal_subsequence.lp".
#show.
#show superfluous/1.

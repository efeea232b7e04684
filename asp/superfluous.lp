%*! Root: the superfluous steps, as the brave consequences of choosing a valid subsequence.
Run:  clingo asp/superfluous.lp INSTANCE --enum-mode=brave
Shows: superfluous(T).
*%
#include "lib/input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/run.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/subsequence.lp".
#defined candidate/2.
#defined negate/2.
#show.
#show superfluous/1.

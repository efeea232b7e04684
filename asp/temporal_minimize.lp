%*! Root, temporal plans: a smallest valid subset of the plan's steps, at their own times.
Run:  clingo asp/temporal_minimize.lp INSTANCE
Shows: in(J), the steps kept; superfluous(T), the steps it leaves out.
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
#include "lib/fewest_steps.lp".
#show.
#show in/1.
#show superfluous/1.

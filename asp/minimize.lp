%*! Root: a shortest valid subsequence of the plan, by optimisation over lib/subsequence.lp.
Run:  clingo asp/minimize.lp INSTANCE
      (the last model printed is optimal once clingo says OPTIMUM FOUND)
Shows: in(J), the steps kept; superfluous(T), the steps this subsequence leaves out.
*%
#include "lib/input.lp".
#include "lib/basics.lp".
#include "lib/order.lp".
#include "lib/run.lp".
#include "lib/formulas.lp".
#include "lib/conditions.lp".
#include "lib/subsequence.lp".
#include "lib/fewest_steps.lp".
#defined candidate/2.
#defined negate/2.
#show.
#show in/1.
#show superfluous/1.

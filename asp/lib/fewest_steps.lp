%*! Prefer runs with fewer steps: an optimisation over which steps run.
Reads:   in/1 (lib/counterfactual.lp or lib/subsequence.lp).
Defines: nothing; one #minimize, one unit per step that runs.
In the counterfactual search the steps before the negated fact always run, so this minimizes
the kept steps of a witness; over the whole plan it gives a shortest valid subsequence.
*%
#minimize { 1,J : in(J) }.

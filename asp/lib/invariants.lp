%*! Invariants (over all) in a run of lib/run.lp over a temporal plan's happenings.
Reads:   invariant/2, inv_formula/2, during/2 (lib/temporal_input.lp), followed/1.
Defines: for lib/run.lp, reads(A,K): an invariant reads atom A in state s_K; for
         lib/formulas.lp, ask(run,N,K): its formulas are evaluated there. The constraints
         that use them are the counterfactual's and the subsequence's, which say whose
         invariants must hold where.
*%
reads(A,K) :- invariant(pos(A),J), during(J,K), followed(A).
reads(A,K) :- invariant(neg(A),J), during(J,K), followed(A).
ask(run,N,K) :- inv_formula(N,J), during(J,K).

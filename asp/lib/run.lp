%*! A run of some of the plan's steps, with at most one fact negated before one step, read
sparsely: an atom's value is followed only through the points that write it.
Reads:   runs/1 (the points of time that run: the steps, or a temporal plan's happenings),
         negated/2 and cand/2 (the negated fact, if any, and the facts that may be: the
         counterfactual's negate/2 and candidate/2, placed at the time they are read),
         followed/1 (the atoms this run follows), add/2, del/2, init/1, pre/2, goal/1,
         length/1, and lib/order.lp's last_before/3. lib/conditions.lp adds the points,
         writes and reads of formulas and conditional effects, and own_point/1
         (which decide.lp and demanders.lp give every atom).
Defines: point(A,K)     a point that may change atom A: K = 2J+1 is step J, K = 2S is a
                        negation before step S (only for an atom in own_point/1, below).
         prev(A,K,P)    P is the point of A before K (#inf: none, A has its initial value).
         read(A,T,P)    consumer T (a step, or the goal at time N) sees A as point P left it.
         flip_at(A,P,S) a negation of A before step S is applied to A's point P.
         flipped(A,P)   the negated fact is about A, and is applied to A's point P.
         writes(A,J)    step J runs and writes A (lib/conditions.lp: or an effect that fired).
         true(A,P)      A is true after point P in this run.
         run_holds(F,T) fact F holds for consumer T in this run.
Only steps and points that touch an atom are visited, and the point before another is found
through lib/order.lp's blocks, so the program grows with the plan's effects and preconditions
(and an atom's points in one block of 64), not with atoms times steps, nor with the square of
an atom's points.

A negation before step S is applied to the point P of A before 2S rather than being a point
of its own. The steps before S all run (lib/counterfactual.lp), so nothing writes A between
P and 2S; and the run is read only by the kept steps after S and by the goal, so no read
between P and 2S matters. So A may as well be negated right after P, and the candidates add
no points to the chains of true/2 that every solve propagates (on termes p04 they were 6,000
of its 7,300 true/2 atoms). The exception is an atom the conditions of conditional effects
read (own_point/1, lib/conditions.lp): a step before S whose effect's condition reads A must
see it as the plan has it, so there the negation is a point 2S of its own. The brave roots
(decide.lp, demanders.lp) make every atom such an atom: their enumeration was slower without
the points (the plain search on gripper p07: 33.7 s with them, over 100 s without).
*%
point(A,2*J+1) :- add(A,J), followed(A).
point(A,2*J+1) :- del(A,J), followed(A).
point(A,2*S) :- cand(pos(A),S), own_point(A).
point(A,2*S) :- cand(neg(A),S), own_point(A).
element(point(A),K) :- point(A,K).
query(point(A),K) :- point(A,K).
prev(A,K,P) :- point(A,K), last_before(point(A),K,P).

reads(A,T) :- pre(pos(A),T), followed(A).
reads(A,T) :- pre(neg(A),T), followed(A).
reads(A,N) :- goal(pos(A)), length(N), followed(A).
reads(A,N) :- goal(neg(A)), length(N), followed(A).
query(point(A),2*T) :- reads(A,T).
read(A,T,P) :- reads(A,T), last_before(point(A),2*T,P).

query(point(A),2*S) :- cand(pos(A),S), not own_point(A).
query(point(A),2*S) :- cand(neg(A),S), not own_point(A).
flip_at(A,P,S) :- cand(pos(A),S), not own_point(A), last_before(point(A),2*S,P).
flip_at(A,P,S) :- cand(neg(A),S), not own_point(A), last_before(point(A),2*S,P).
flipped(A,P) :- negated(pos(A),S), flip_at(A,P,S).
flipped(A,P) :- negated(neg(A),S), flip_at(A,P,S).
#defined own_point/1.

true(A,#inf) :- init(A), not flipped(A,#inf).
true(A,P) :- negated(neg(A),S), flip_at(A,P,S).
writes(A,J) :- point(A,2*J+1), runs(J), add(A,J).
writes(A,J) :- point(A,2*J+1), runs(J), del(A,J).
true(A,2*J+1) :- point(A,2*J+1), runs(J), add(A,J), not flipped(A,2*J+1).
true(A,2*J+1) :- point(A,2*J+1), not writes(A,J), prev(A,2*J+1,P), true(A,P),
                 not flipped(A,2*J+1).
true(A,2*S) :- negated(neg(A),S), own_point(A).
true(A,2*S) :- point(A,2*S), not negated(pos(A),S), not negated(neg(A),S),
               prev(A,2*S,P), true(A,P).

run_holds(pos(A),T) :- read(A,T,P), true(A,P).
run_holds(neg(A),T) :- read(A,T,P), not true(A,P).
#defined cand/2.
#defined negated/2.

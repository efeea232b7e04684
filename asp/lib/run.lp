%*! A run of some of the plan's steps, with at most one fact negated before one step, read
sparsely: an atom's value is followed only through the points that write it.
Reads:   in/1 (the steps that run), negate/2 and candidate/2 (the negated fact, if any),
         followed/1 (the atoms this run follows), add/2, del/2, init/1, pre/2, goal/1,
         length/1, and lib/order.lp's last_before/3. lib/conditions.lp adds the points,
         writes and reads of formulas and conditional effects.
Defines: point(A,K)     a point that may change atom A: K = 2J+1 is step J, K = 2S is a
                        negation before step S.
         prev(A,K,P)    P is the point of A before K (#inf: none, A has its initial value).
         read(A,T,P)    consumer T (a step, or the goal at time N) sees A as point P left it.
         writes(A,J)    step J runs and writes A (lib/conditions.lp: or an effect that fired).
         true(A,P)      A is true after point P in this run.
         run_holds(F,T) fact F holds for consumer T in this run.
Only steps and points that touch an atom are visited, and the point before another is found
through lib/order.lp's tree, so the program grows with the plan's effects and preconditions
(times a logarithm), not with atoms times steps, nor with the square of an atom's points.
*%
point(A,2*J+1) :- add(A,J), followed(A).
point(A,2*J+1) :- del(A,J), followed(A).
point(A,2*S) :- candidate(pos(A),S).
point(A,2*S) :- candidate(neg(A),S).
element(point(A),K) :- point(A,K).
query(point(A),K) :- point(A,K).
prev(A,K,P) :- point(A,K), last_before(point(A),K,P).

reads(A,T) :- pre(pos(A),T), followed(A).
reads(A,T) :- pre(neg(A),T), followed(A).
reads(A,N) :- goal(pos(A)), length(N), followed(A).
reads(A,N) :- goal(neg(A)), length(N), followed(A).
query(point(A),2*T) :- reads(A,T).
read(A,T,P) :- reads(A,T), last_before(point(A),2*T,P).

true(A,#inf) :- init(A).
writes(A,J) :- point(A,2*J+1), in(J), add(A,J).
writes(A,J) :- point(A,2*J+1), in(J), del(A,J).
true(A,2*J+1) :- point(A,2*J+1), in(J), add(A,J).
true(A,2*J+1) :- point(A,2*J+1), not writes(A,J), prev(A,2*J+1,P), true(A,P).
true(A,2*S) :- negate(neg(A),S).
true(A,2*S) :- point(A,2*S), not negate(pos(A),S), not negate(neg(A),S),
               prev(A,2*S,P), true(A,P).

run_holds(pos(A),T) :- read(A,T,P), true(A,P).
run_holds(neg(A),T) :- read(A,T,P), not true(A,P).

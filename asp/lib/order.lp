%*! The last element before a key in a sorted set, without comparing every pair of elements.
Reads:   element(S,K)  the integer K >= 0 is in set S (S is any term naming the set).
         query(S,K)    the last element of S before K is asked for.
         length(N)     every key is below 2N+2.
Defines: last_before(S,K,P)  P is the largest element of S below K (#inf: none), for each
                             query(S,K).
A small set is searched whole. In a large one, the keys are the leaves of a binary tree of
blocks: block B of level L holds the keys K with K / 2**L = B, and top/4 is the largest element
of each block. The keys below K are exactly those of the left siblings of the blocks on the
path from K up to the root (one per 1-bit of K), so the answer is the largest top among at most
one block per level. This grows with (elements + queries) times the number of levels, where a
#max over all smaller elements grows with elements times queries: quadratic for an atom that a
long plan writes often.
*%
set(S) :- element(S,_).
large(S) :- set(S), #count { K : element(S,K) } > 64.
last_before(S,K,P) :- query(S,K), not large(S), P = #max { Q : element(S,Q), Q < K }.

level(0).
level(L+1) :- level(L), length(N), 2**L <= 2*N+2.
in_block(S,L,K/(2**L),K) :- element(S,K), large(S), level(L).
top(S,L,B,M) :- in_block(S,L,B,_), M = #max { K : in_block(S,L,B,K) }.
% the block is computed first, in a rule of its own, so that top/4 is looked up, not scanned
left_block(S,K,L,B-1) :- query(S,K), large(S), level(L), B = K/(2**L), B\2 = 1.
left_top(S,K,M) :- left_block(S,K,L,B), top(S,L,B,M).
last_before(S,K,P) :- query(S,K), large(S), P = #max { M : left_top(S,K,M) }.

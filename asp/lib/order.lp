%*! The last element before a key in a sorted set, without comparing every pair of elements.
Reads:   element(S,K)  the integer K >= 0 is in set S (S is any term naming the set).
         query(S,K)    the last element of S before K is asked for.
Defines: last_before(S,K,P)  P is the largest element of S below K (#inf: none), for each
                             query(S,K).
A small set is searched whole. A large one is cut into blocks of 64 keys (block B holds the
keys K with K / 64 = B): a query looks at the elements of its own block below it, and at
prior/3, the largest element of all the blocks before its own. prior/3 is carried from one
block to the next, from the set's first element to its last query, so it costs a set one atom
per block of that span. In all, this grows with the elements, the queries times the elements
of one block, and each large set's span / 64 (a set is large only if it has over 64 elements,
so there are at most elements / 64 of them). A #max over all smaller elements grows with elements times
queries: quadratic for an atom that a long plan writes often. The binary tree of blocks this
replaced grew with (elements + queries) times log2 of the length, and grounded 2.2 million
atoms for the links of hanoi's 10,239 steps (asp/link_windows.lp, 7.4 s), where the whole
program grounds 0.77 million now (2.7 s).
*%
set(S) :- element(S,_).
large(S) :- set(S), #count { K : element(S,K) } > 64.
last_before(S,K,P) :- query(S,K), not large(S), P = #max { Q : element(S,Q), Q < K }.

in_block(S,K/64,K) :- element(S,K), large(S).
top(S,B,M) :- in_block(S,B,_), M = #max { K : in_block(S,B,K) }.
filled(S,B) :- top(S,B,_).
first_block(S,F) :- large(S), F = #min { K/64 : element(S,K) }.
last_block(S,L) :- large(S), L = #max { K/64 : query(S,K) }.
span(S,B) :- first_block(S,F), last_block(S,L), B = F+1..L.
prior(S,B,M) :- span(S,B), top(S,B-1,M).
prior(S,B,M) :- span(S,B), not filled(S,B-1), prior(S,B-1,M).
% the block is computed first, in a rule of its own, so that in_block/3 and prior/3 are
% looked up by it, not scanned
query_block(S,K,K/64) :- query(S,K), large(S).
last_before(S,K,P) :- query_block(S,K,B),
                      P = #max { Q : in_block(S,B,Q), Q < K; M : prior(S,B,M) }.

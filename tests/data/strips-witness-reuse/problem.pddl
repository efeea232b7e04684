(define (problem random-p) (:domain random) (:init (p a) (r a a) (r a b)) (:goal (and (not (r a b)))))

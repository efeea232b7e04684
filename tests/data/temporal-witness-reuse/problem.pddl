(define (problem random-time-p) (:domain random-time) (:init (p0) (p1) (p2) (p3)) (:goal (and (not (p1)) (not (p2)))))

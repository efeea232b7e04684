(define (domain coke)
  (:requirements :strips)
  (:predicates (p))
  ((x)))

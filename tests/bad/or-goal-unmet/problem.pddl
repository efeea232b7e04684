; Serve the coke or empty the fridge: refilling alone does neither.
(define (problem serve-coke)
  (:domain coke)
  (:requirements :disjunctive-preconditions)
  (:objects coke - drink)
  (:init (inFridge coke))
  (:goal (or (served coke) (not (inFridge coke)))))

; The temporal door of design-temporal.md section 5.
(define (domain door-temporal)
  (:requirements :strips :durative-actions :negative-preconditions)
  (:predicates (open) (protected) (at ?a) (connected ?a ?b))
  (:durative-action open-door
    :parameters ()
    :duration (= ?duration 2)
    :condition (at start (not (open)))
    :effect (and (at start (not (protected))) (at end (open))))
  (:durative-action close-door
    :parameters ()
    :duration (= ?duration 2)
    :condition (at start (open))
    :effect (and (at end (not (open))) (at end (protected))))
  (:durative-action move
    :parameters (?a ?b)
    :duration (= ?duration 5)
    :condition (and (at start (at ?a)) (at start (connected ?a ?b)) (over all (open)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)))))

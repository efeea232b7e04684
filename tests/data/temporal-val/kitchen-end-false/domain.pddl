; A small domain with an at-end condition and no invariant.
(define (domain kitchen)
  (:requirements :strips :durative-actions :negative-preconditions)
  (:predicates (have-match) (fire) (have-pan) (cooked))
  (:durative-action light
    :parameters ()
    :duration (= ?duration 1)
    :condition (at start (have-match))
    :effect (and (at start (not (have-match))) (at end (fire))))
  (:durative-action cook
    :parameters ()
    :duration (= ?duration 3)
    :condition (and (at start (have-pan)) (at end (fire)))
    :effect (at end (cooked)))
  (:durative-action extinguish
    :parameters ()
    :duration (= ?duration 1)
    :condition (at start (fire))
    :effect (at end (not (fire)))))

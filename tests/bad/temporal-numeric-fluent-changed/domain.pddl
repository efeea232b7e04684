; A function that a durative action's effect changes is a numeric fluent: aspexplain reads
; functions only as durations (design-temporal.md section 1), and refuses the effect by name.
(define (domain coke)
  (:requirements :strips :durative-actions :typing :numeric-fluents)
  (:types drink)
  (:predicates (inFridge ?d - drink) (served ?d - drink))
  (:functions (stock ?d - drink))
  (:durative-action Serve
    :parameters (?d - drink)
    :duration (= ?duration 2)
    :condition (at start (inFridge ?d))
    :effect (and (at start (not (inFridge ?d))) (at end (served ?d))
                 (at end (decrease (stock ?d) 1))))
  (:durative-action RefillFridge
    :parameters (?d - drink)
    :duration (= ?duration 1)
    :condition (at start (not (inFridge ?d)))
    :effect (at end (inFridge ?d))))

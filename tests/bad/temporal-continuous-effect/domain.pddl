; A durative action whose effect changes a function continuously (#t): PDDL 2.1 level 4,
; which aspexplain refuses by name (design-temporal.md section 1).
(define (domain coke)
  (:requirements :strips :durative-actions :typing :numeric-fluents)
  (:types drink)
  (:predicates (inFridge ?d - drink) (served ?d - drink))
  (:functions (chill ?d - drink))
  (:durative-action Serve
    :parameters (?d - drink)
    :duration (= ?duration 2)
    :condition (at start (inFridge ?d))
    :effect (and (at start (not (inFridge ?d))) (at end (served ?d))
                 (decrease (chill ?d) (* #t 1))))
  (:durative-action RefillFridge
    :parameters (?d - drink)
    :duration (= ?duration 1)
    :condition (at start (not (inFridge ?d)))
    :effect (at end (inFridge ?d))))

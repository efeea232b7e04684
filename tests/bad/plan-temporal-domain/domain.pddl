; The paper's door (Lindner & Olz 2022), with durative actions: design-temporal.md section 5.
; Opening the door takes away the office's sound protection at its start; the door is open
; only at its end. Moving needs the door open throughout.
(define (domain door-temporal)
  (:requirements :strips :typing :negative-preconditions :durative-actions)
  (:types location)
  (:predicates (open) (protected) (at ?l - location) (connected ?a ?b - location))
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
    :parameters (?a ?b - location)
    :duration (= ?duration 5)
    :condition (and (at start (at ?a)) (at start (connected ?a ?b)) (over all (open)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)))))

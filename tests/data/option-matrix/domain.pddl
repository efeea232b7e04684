; A robot carries two balls from room a to room b, one at a time (issue 26's option matrix:
; its witnesses have a shortest one that differs, so --shortest-witness shows; the doors
; between the rooms are facts no step changes, so --static shows).
(define (domain carry)
  (:requirements :strips)
  (:predicates (robot-at ?r) (ball-at ?b ?r) (holding ?b) (free) (door ?from ?to))
  (:action move :parameters (?from ?to)
    :precondition (and (robot-at ?from) (door ?from ?to))
    :effect (and (robot-at ?to) (not (robot-at ?from))))
  (:action pick :parameters (?b ?r)
    :precondition (and (ball-at ?b ?r) (robot-at ?r) (free))
    :effect (and (holding ?b) (not (ball-at ?b ?r)) (not (free))))
  (:action drop :parameters (?b ?r)
    :precondition (and (holding ?b) (robot-at ?r))
    :effect (and (ball-at ?b ?r) (free) (not (holding ?b)))))

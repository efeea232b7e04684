; The worked example of design-adl.md section 5: a switch that toggles a lamp with two
; conditional effects, and reading, which needs the light.
(define (domain lamp)
  (:requirements :strips :negative-preconditions :conditional-effects)
  (:predicates (on) (read-done))
  (:action press
    :parameters ()
    :effect (and (when (on) (not (on)))
                 (when (not (on)) (on))))
  (:action read
    :parameters ()
    :precondition (on)
    :effect (read-done)))

; The proxemics-aware robot of Lindner & Olz (RO-MAN 2022), Sect. IV-C.
; Passing close by reaches the goal pose but violates a proxemic norm; saying sorry
; compensates any violation and needs nothing.
(define (domain proxemics)
  (:requirements :strips :negative-preconditions)
  (:predicates
    (atGoalPose)
    (violation))

  (:action ClosePassby
    :parameters ()
    :effect (and (atGoalPose) (violation)))

  (:action SaySorry
    :parameters ()
    :effect (not (violation))))

; The TIAGo demonstrator of Lindner & Olz (RO-MAN 2022), Sect. VI.
; As the paper lists it: MoveOfficeLab does not need the door open, so opening and
; closing the door are superfluous (a valid subsequence of the plan leaves both out).
(define (domain door)
  (:requirements :strips :negative-preconditions)
  (:predicates
    (labOpen)
    (soundProtected)
    (inOffice)
    (inLab))

  (:action AskHumanToOpenLabDoor
    :parameters ()
    :effect (and (labOpen) (not (soundProtected))))

  (:action AskHumanToCloseLabDoor
    :parameters ()
    :effect (and (not (labOpen)) (soundProtected)))

  (:action MoveOfficeLab
    :parameters ()
    :precondition (inOffice)
    :effect (and (not (inOffice)) (inLab))))

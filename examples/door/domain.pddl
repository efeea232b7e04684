; The TIAGo demonstrator of Lindner & Olz (RO-MAN 2022), Sect. VI.
; The lab door must be open to move through it; while it is open, the office is not
; sound-protected. The paper's listing leaves labOpen out of MoveOfficeLab's precondition;
; without it, opening and closing the door would be superfluous.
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
    :precondition (and (inOffice) (labOpen))
    :effect (and (not (inOffice)) (inLab))))

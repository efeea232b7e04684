; The chair-carrying robot of Lindner & Olz (RO-MAN 2022), Sect. V-C.
(define (domain chair)
  (:requirements :strips :negative-preconditions)
  (:predicates
    (chairInOffice)
    (chairInHallway))

  (:action BringChairToHallway
    :parameters ()
    :precondition (chairInOffice)
    :effect (and (not (chairInOffice)) (chairInHallway))))

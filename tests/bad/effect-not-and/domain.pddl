; The coke-serving robot of Lindner & Olz (RO-MAN 2022), Sect. IV-B.1.
; The fridge holds one coke at a time, so refilling needs an empty fridge.
(define (domain coke)
  (:requirements :strips :negative-preconditions :typing)
  (:types drink)
  (:predicates
    (inFridge ?d - drink)
    (served ?d - drink))

  (:action Serve
    :parameters (?d - drink)
    :precondition (inFridge ?d)
    :effect (and (not (and (inFridge ?d))) (served ?d)))

  (:action RefillFridge
    :parameters (?d - drink)
    :precondition (not (inFridge ?d))
    :effect (inFridge ?d)))

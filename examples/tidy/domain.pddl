; A robot that tidies up: it carries what it holds from room to room (a conditional effect
; of moving), and closes every door of the room it is in at once (a forall effect).
(define (domain tidy)
  (:requirements :adl)
  (:types room door item)
  (:predicates
    (robot-in ?r - room)
    (in ?i - item ?r - room)
    (holding ?i - item)
    (hand-free)
    (door-of ?d - door ?r - room)
    (open ?d - door))

  (:action pick-up
    :parameters (?i - item ?r - room)
    :precondition (and (robot-in ?r) (in ?i ?r) (hand-free))
    :effect (and (holding ?i) (not (hand-free))))

  (:action put-down
    :parameters (?i - item)
    :precondition (holding ?i)
    :effect (and (not (holding ?i)) (hand-free)))

  (:action open-door
    :parameters (?d - door)
    :precondition (exists (?r - room) (and (robot-in ?r) (door-of ?d ?r)))
    :effect (open ?d))

  (:action move
    :parameters (?from ?to - room ?d - door)
    :precondition (and (robot-in ?from) (door-of ?d ?from) (door-of ?d ?to) (open ?d)
                       (not (= ?from ?to)))
    :effect (and (not (robot-in ?from)) (robot-in ?to)
                 (forall (?i - item)
                   (when (holding ?i) (and (not (in ?i ?from)) (in ?i ?to))))))

  (:action close-doors
    :parameters (?r - room)
    :precondition (robot-in ?r)
    :effect (forall (?d - door) (when (door-of ?d ?r) (not (open ?d))))))

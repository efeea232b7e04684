; Bring the cup from the office to the kitchen, and leave every door closed behind you.
(define (problem cup-to-kitchen)
  (:domain tidy)
  (:objects office hall kitchen - room
            office-door kitchen-door - door
            cup - item)
  (:init (robot-in office) (in cup office) (hand-free)
         (door-of office-door office) (door-of office-door hall)
         (door-of kitchen-door hall) (door-of kitchen-door kitchen))
  (:goal (and (in cup kitchen) (not (holding cup))
              (forall (?d - door) (not (open ?d))))))

(define (problem p) (:domain tiny)
  (:objects a - room)
  (:init (at-robby b))
  (:goal (free)))

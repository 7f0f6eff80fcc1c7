(define (problem p) (:domain tiny)
  (:objects a - room)
  (:init (at-robot a))
  (:goal (free)))

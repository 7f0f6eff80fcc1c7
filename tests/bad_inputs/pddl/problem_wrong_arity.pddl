(define (problem p) (:domain tiny)
  (:objects a b - room)
  (:init (at-robby a b))
  (:goal (free)))

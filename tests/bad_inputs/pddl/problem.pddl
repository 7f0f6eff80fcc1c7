(define (problem p) (:domain tiny)
  (:objects a b - room)
  (:init (at-robby a) (connected a b))
  (:goal (at-robby b)))

(define (problem p) (:domain tiny)
  (:objects a - rom)
  (:init) (:goal (free)))

(define (problem tiny) (:domain tiny) (:init) (:goal (p)))

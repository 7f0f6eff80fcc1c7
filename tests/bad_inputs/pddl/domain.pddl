; A well-formed little domain for the problem cases.
(define (domain tiny)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at-robby ?r - room) (connected ?a ?b - room) (free))
  (:action move
    :parameters (?from ?to - room)
    :precondition (and (at-robby ?from) (connected ?from ?to))
    :effect (and (at-robby ?to) (not (at-robby ?from)))))

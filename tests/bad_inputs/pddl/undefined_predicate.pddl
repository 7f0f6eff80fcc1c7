(define (domain tiny)
  (:predicates (p ?a))
  (:action a :parameters (?a)
    :precondition (q ?a) :effect (p ?a)))

(define (domain tiny)
  (:predicates (p ?a))
  (:action a :parameters (?a)
    :effect (p ?b)))

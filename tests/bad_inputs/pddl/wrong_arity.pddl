(define (domain tiny)
  (:predicates (p ?a))
  (:action a :parameters (?a ?b)
    :effect (p ?a ?b)))

(define (domain tiny)
  (:predicates (p))
  (:action a :parameters () :effect (p))
  (:action a :parameters () :effect (not (p))))

(define (domain tiny) (:functions (f)) (:predicates (p))
  (:action a :parameters () :effect (assign (f) 1)))

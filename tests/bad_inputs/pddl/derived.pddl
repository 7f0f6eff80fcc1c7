(define (domain tiny)
  (:predicates (p))
  (:derived (p) (p)))

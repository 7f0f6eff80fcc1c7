(define (domain tiny) (:predicates (p)))
)

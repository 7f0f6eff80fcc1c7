(define (domain tiny) ; comment
  (:predicates (p ?a
  #%$@! ))))))

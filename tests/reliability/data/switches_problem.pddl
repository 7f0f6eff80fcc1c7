(define (problem never) (:domain switches)
  (:init (token))
  (:goal (and (a) (b) (on0))))

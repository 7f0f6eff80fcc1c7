; stack.pddl for a robot that cannot move its base (no SRDF group 'base', e.g. the Panda):
; the same actions without base poses and without move-base; what the arm reaches is in
; the problem's grasp-of and putdown-of facts. Keep the two files alike.
(define (domain stack)
  (:requirements :strips :typing :negative-preconditions :equality
                 :universal-preconditions :conditional-effects)
  (:types
    arm obj location pose_ref - object
    grasp_pose putdown_pose - pose_ref)
  (:predicates
    (empty ?a - arm)
    (holding ?a - arm ?o - obj)
    (grasp-of ?g - grasp_pose ?a - arm ?o - obj)
    (putdown-of ?p - putdown_pose ?a - arm ?target - object)  ; into a location or onto an obj
    (at ?o - obj ?l - location)
    (on ?o - obj ?below - obj)
    (clear ?o - obj)
    (fits-on ?o - obj ?below - obj)             ; ?o is no wider than ?below (Hanoi's rule)
    (obstructs ?blocker - obj ?p - pose_ref ?o - obj)
    (obstructs-from ?blocker - obj ?l - location ?p - pose_ref ?o - obj) ; it did so standing in ?l
    (out-of-reach ?p - pose_ref))       ; refinement found no IK solution for ?p

  (:action grasp
    :parameters (?a - arm ?o - obj ?g - grasp_pose)
    :precondition (and (forall (?h - arm) (empty ?h))
                       (grasp-of ?g ?a ?o) (clear ?o)
                       (not (out-of-reach ?g))
                       (forall (?x - obj) (not (obstructs ?x ?g ?o))))
    :effect (and (holding ?a ?o) (not (empty ?a))
                 (forall (?l - location) (not (at ?o ?l)))
                 (forall (?y - obj) (when (on ?o ?y) (and (not (on ?o ?y)) (clear ?y))))))

  (:action putdown
    :parameters (?a - arm ?o - obj ?p - putdown_pose ?l - location)
    :precondition (and (holding ?a ?o) (putdown-of ?p ?a ?l)
                       (not (out-of-reach ?p))
                       (forall (?x - obj) (not (obstructs ?x ?p ?o)))
                       (forall (?x - obj) (not (at ?x ?l))))
    :effect (and (not (holding ?a ?o)) (empty ?a) (at ?o ?l)
                 (forall (?p - pose_ref ?y - obj)
                   (when (not (obstructs-from ?o ?l ?p ?y)) (not (obstructs ?o ?p ?y))))
                 ; back where it was in the way, it is in the way again
                 (forall (?p - pose_ref ?y - obj)
                   (when (obstructs-from ?o ?l ?p ?y) (obstructs ?o ?p ?y)))))

  (:action stack
    :parameters (?a - arm ?o - obj ?p - putdown_pose ?below - obj)
    :precondition (and (holding ?a ?o) (putdown-of ?p ?a ?below)
                       (clear ?below) (fits-on ?o ?below) (not (= ?o ?below))
                       (not (out-of-reach ?p))
                       (forall (?x - obj) (not (obstructs ?x ?p ?o))))
    :effect (and (not (holding ?a ?o)) (empty ?a) (on ?o ?below) (not (clear ?below))
                 (forall (?p - pose_ref ?y - obj) (not (obstructs ?o ?p ?y))))))

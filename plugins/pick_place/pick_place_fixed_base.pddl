; pick_place.pddl for a robot that cannot move its base (no SRDF group 'base', e.g. the
; Panda): the same actions without base poses. There is no move-base, and grasp and
; putdown take no ?b: what the arm reaches from where the robot stands is already in the
; problem's grasp-of and putdown-of facts, which are written only for the arms that reach
; their target. Keep the two files alike.
(define (domain pick-place)
  (:requirements :strips :typing :negative-preconditions :equality
                 :universal-preconditions :conditional-effects)
  (:types
    arm obj location pose_ref - object
    grasp_pose putdown_pose - pose_ref)
  (:predicates
    (empty ?a - arm)
    (holding ?a - arm ?o - obj)
    (grasp-of ?g - grasp_pose ?a - arm ?o - obj)
    (putdown-of ?p - putdown_pose ?a - arm ?l - location)
    (at ?o - obj ?l - location)
    (may-place ?o - obj ?l - location)          ; ?o may be put down in ?l
    (obstructs ?blocker - obj ?p - pose_ref ?o - obj)
    (obstructs-from ?blocker - obj ?l - location ?p - pose_ref ?o - obj) ; it did so standing in ?l
    (out-of-reach ?p - pose_ref))       ; refinement found no IK solution for ?p

  (:action grasp
    :parameters (?a - arm ?o - obj ?g - grasp_pose)
    :precondition (and (empty ?a) (grasp-of ?g ?a ?o)
                       (not (out-of-reach ?g))
                       (forall (?x - obj) (not (obstructs ?x ?g ?o))))
    :effect (and (holding ?a ?o) (not (empty ?a))
                 (forall (?l - location) (not (at ?o ?l)))))

  (:action putdown
    :parameters (?a - arm ?o - obj ?p - putdown_pose ?l - location)
    :precondition (and (holding ?a ?o) (putdown-of ?p ?a ?l) (may-place ?o ?l)
                       (not (out-of-reach ?p))
                       (forall (?x - obj) (not (obstructs ?x ?p ?o)))
                       (forall (?x - obj) (not (at ?x ?l))))
    :effect (and (not (holding ?a ?o)) (empty ?a) (at ?o ?l)
                 (forall (?p - pose_ref ?y - obj)
                   (when (not (obstructs-from ?o ?l ?p ?y)) (not (obstructs ?o ?p ?y))))
                 ; back where it was in the way, it is in the way again
                 (forall (?p - pose_ref ?y - obj)
                   (when (obstructs-from ?o ?l ?p ?y) (obstructs ?o ?p ?y))))))

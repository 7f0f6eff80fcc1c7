; Stacking objects with symbolic pose references: the pick-place domain's grasps, putdowns
; and base motions, plus `stack`, which puts the held object onto another one. A goal is a
; conjunction of (on ?top ?below), e.g. a tower of three. Putdown poses onto an object
; (pd_<object>_<arm>) are refined like those into a region; an object is clear when
; nothing stands on it. The robot carries one object at a time (a grasp needs every hand
; empty): a second object held while the first is stacked would hang in the way. Failure
; facts are the pick-place domain's (obstructs ...). A wider object never goes onto a
; narrower one (fits-on, from the shapes), as in the Tower of Hanoi.
(define (domain stack)
  (:requirements :strips :typing :negative-preconditions :equality
                 :universal-preconditions :disjunctive-preconditions
                 :existential-preconditions :conditional-effects)
  (:types
    arm obj location base_pose pose_ref - object
    grasp_pose putdown_pose - pose_ref)
  (:predicates
    (robot-at ?b - base_pose)
    (reaches ?b - base_pose ?a - arm ?target - object) ; from ?b, arm ?a may reach ?target
    (empty ?a - arm)
    (holding ?a - arm ?o - obj)
    (grasp-of ?g - grasp_pose ?a - arm ?o - obj)
    (putdown-of ?p - putdown_pose ?a - arm ?target - object)  ; into a location or onto an obj
    (at ?o - obj ?l - location)
    (on ?o - obj ?below - obj)
    (unmoved ?o - obj)                          ; ?o stands where it started
    ; ?o is in a tower that is reached as ?x is: ?x a location the tower stands in, or an
    ; unmoved object at its bottom (reached where it started)
    (above ?o - obj ?x - object)
    (clear ?o - obj)
    (fits-on ?o - obj ?below - obj)             ; ?o is no wider than ?below (Hanoi's rule)
    (obstructs ?blocker - obj ?p - pose_ref ?o - obj)
    (obstructs-from ?blocker - obj ?l - location ?p - pose_ref ?o - obj) ; it did so standing in ?l
    (out-of-reach ?p - pose_ref ?b - base_pose))       ; refinement found no IK solution for ?p from ?b

  (:action move-base
    :parameters (?from ?to - base_pose)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (not (robot-at ?from)) (robot-at ?to)))

  (:action grasp
    :parameters (?a - arm ?o - obj ?g - grasp_pose ?b - base_pose)
    :precondition (and (robot-at ?b) (forall (?h - arm) (empty ?h))
                       (grasp-of ?g ?a ?o) (clear ?o)
                       ; reached where it started, or as the tower it stands in
                       (or (and (unmoved ?o) (reaches ?b ?a ?o))
                           (exists (?x - object) (and (above ?o ?x) (reaches ?b ?a ?x))))
                       (not (out-of-reach ?g ?b))
                       (forall (?x - obj) (not (obstructs ?x ?g ?o))))
    :effect (and (holding ?a ?o) (not (empty ?a)) (not (unmoved ?o))
                 (forall (?l - location) (not (at ?o ?l)))
                 (forall (?x - object) (not (above ?o ?x)))
                 (forall (?y - obj) (when (on ?o ?y) (and (not (on ?o ?y)) (clear ?y))))))

  (:action putdown
    :parameters (?a - arm ?o - obj ?p - putdown_pose ?l - location ?b - base_pose)
    :precondition (and (robot-at ?b) (reaches ?b ?a ?l) (holding ?a ?o) (putdown-of ?p ?a ?l)
                       (not (out-of-reach ?p ?b))
                       (forall (?x - obj) (not (obstructs ?x ?p ?o)))
                       (forall (?x - obj) (not (at ?x ?l))))
    :effect (and (not (holding ?a ?o)) (empty ?a) (at ?o ?l) (above ?o ?l)
                 (forall (?p - pose_ref ?y - obj)
                   (when (not (obstructs-from ?o ?l ?p ?y)) (not (obstructs ?o ?p ?y))))
                 ; back where it was in the way, it is in the way again
                 (forall (?p - pose_ref ?y - obj)
                   (when (obstructs-from ?o ?l ?p ?y) (obstructs ?o ?p ?y)))))

  (:action stack
    :parameters (?a - arm ?o - obj ?p - putdown_pose ?below - obj ?b - base_pose)
    :precondition (and (robot-at ?b) (holding ?a ?o) (putdown-of ?p ?a ?below)
                       (clear ?below) (fits-on ?o ?below) (not (= ?o ?below))
                       (or (and (unmoved ?below) (reaches ?b ?a ?below))
                           (exists (?x - object) (and (above ?below ?x) (reaches ?b ?a ?x))))
                       (not (out-of-reach ?p ?b))
                       (forall (?x - obj) (not (obstructs ?x ?p ?o))))
    :effect (and (not (holding ?a ?o)) (empty ?a) (on ?o ?below) (not (clear ?below))
                 (forall (?x - object) (when (above ?below ?x) (above ?o ?x)))
                 (when (unmoved ?below) (above ?o ?below))
                 (forall (?p - pose_ref ?y - obj) (not (obstructs ?o ?p ?y))))))

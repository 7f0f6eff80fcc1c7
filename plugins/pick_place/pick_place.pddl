; Pick and place with symbolic pose references (Srivastava et al. 2014; Chitnis et al. 2016).
;
; The task planner never sees geometry. Grasp poses, putdown poses and base poses are
; symbols (gp_can1_left, pd_target_left, bp_can1, ...) whose values the refiner samples.
; When refinement fails because an object is in the way, the interface layer adds a fact
; such as (obstructs can2 gp_can1_left can1) and asks for a new plan: the planner then
; has to move can2 away (grasp it and put it down at its stash location) before it can
; use that grasp of can1 again. Putting an object down elsewhere clears every obstruction
; it caused (merely holding it does not: it is still in the way); putting it back in the
; location it stood in when it was in the way, (obstructs-from can2 L gp_can1_left can1),
; restores that obstruction. What an arm reaches from
; a base pose is stated for where each object starts and for each location: an object the
; plan has put down is reached where it then is.
(define (domain pick-place)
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
    (putdown-of ?p - putdown_pose ?a - arm ?l - location)
    (at ?o - obj ?l - location)
    (unmoved ?o - obj)                          ; ?o stands where it started
    (may-place ?o - obj ?l - location)          ; ?o may be put down in ?l
    (obstructs ?blocker - obj ?p - pose_ref ?o - obj)
    (obstructs-from ?blocker - obj ?l - location ?p - pose_ref ?o - obj) ; it did so standing in ?l
    (out-of-reach ?p - pose_ref ?b - base_pose))       ; refinement found no IK solution for ?p from ?b

  (:action move-base
    :parameters (?from ?to - base_pose)
    :precondition (and (robot-at ?from) (not (= ?from ?to)))
    :effect (and (not (robot-at ?from)) (robot-at ?to)))

  (:action grasp
    :parameters (?a - arm ?o - obj ?g - grasp_pose ?b - base_pose)
    :precondition (and (robot-at ?b) (empty ?a) (grasp-of ?g ?a ?o)
                       ; reached where it started, or where the plan put it
                       (or (and (unmoved ?o) (reaches ?b ?a ?o))
                           (exists (?l - location) (and (at ?o ?l) (reaches ?b ?a ?l))))
                       (not (out-of-reach ?g ?b))
                       (forall (?x - obj) (not (obstructs ?x ?g ?o))))
    :effect (and (holding ?a ?o) (not (empty ?a)) (not (unmoved ?o))
                 (forall (?l - location) (not (at ?o ?l)))))

  (:action putdown
    :parameters (?a - arm ?o - obj ?p - putdown_pose ?l - location ?b - base_pose)
    :precondition (and (robot-at ?b) (reaches ?b ?a ?l) (holding ?a ?o) (putdown-of ?p ?a ?l) (may-place ?o ?l)
                       (not (out-of-reach ?p ?b))
                       (forall (?x - obj) (not (obstructs ?x ?p ?o)))
                       (forall (?x - obj) (not (at ?x ?l))))
    :effect (and (not (holding ?a ?o)) (empty ?a) (at ?o ?l)
                 (forall (?p - pose_ref ?y - obj)
                   (when (not (obstructs-from ?o ?l ?p ?y)) (not (obstructs ?o ?p ?y))))
                 ; back where it was in the way, it is in the way again
                 (forall (?p - pose_ref ?y - obj)
                   (when (obstructs-from ?o ?l ?p ?y) (obstructs ?o ?p ?y))))))

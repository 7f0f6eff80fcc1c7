#pragma once
// Small PDDL texts shared by the PDDL tests.

namespace refinery::test {

/// A pick-and-place domain in the style of the TAMP scenarios: a grasp needs that no
/// object obstructs it (forall in a precondition), learned facts add (obstructs ...).
inline const char* kManipulationDomain = R"PDDL(
(define (domain pick-place)
  (:requirements :typing :negative-preconditions :universal-preconditions :equality)
  (:types obj pose - object grasp - pose)
  (:predicates (at ?o - obj ?p - pose) (holding ?o - obj) (handempty)
               (obstructs ?o - obj ?g - grasp ?t - obj) (graspable ?g - grasp ?o - obj)
               (clear-pose ?p - pose))
  (:action grasp
    :parameters (?t - obj ?g - grasp ?p - pose)
    :precondition (and (handempty) (at ?t ?p) (graspable ?g ?t)
                       (forall (?o - obj) (not (obstructs ?o ?g ?t))))
    :effect (and (holding ?t) (not (handempty)) (not (at ?t ?p)) (clear-pose ?p)
                 (forall (?o - obj) (forall (?g2 - grasp) (not (obstructs ?t ?g2 ?o))))))
  (:action place
    :parameters (?t - obj ?p - pose)
    :precondition (and (holding ?t) (clear-pose ?p))
    :effect (and (handempty) (not (holding ?t)) (at ?t ?p) (not (clear-pose ?p)))))
)PDDL";

inline const char* kManipulationProblem = R"PDDL(
(define (problem two-cans)
  (:domain pick-place)
  (:objects can1 can2 - obj gp_can1 gp_can2 - grasp table goal spare - pose)
  (:init (handempty) (at can1 table) (at can2 spare) (clear-pose goal)
         (graspable gp_can1 can1) (graspable gp_can2 can2))
  (:goal (and (at can1 goal))))
)PDDL";

/// Gripper-like, small: for validator and error tests.
inline const char* kTinyDomain = R"PDDL(
; a tiny domain
(define (domain tiny)
  (:requirements :strips :typing)
  (:types room ball)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free) (carry ?b - ball))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?b - ball ?r - room)
    :precondition (and (at ?b ?r) (at-robby ?r) (free))
    :effect (and (carry ?b) (not (at ?b ?r)) (not (free))))
  (:action drop :parameters (?b - ball ?r - room)
    :precondition (and (carry ?b) (at-robby ?r))
    :effect (and (at ?b ?r) (free) (not (carry ?b)))))
)PDDL";

inline const char* kTinyProblem = R"PDDL(
(define (problem tiny-1) (:domain tiny)
  (:objects a b - room ball1 - ball)
  (:init (at-robby a) (at ball1 a) (free))
  (:goal (at ball1 b)))
)PDDL";

}  // namespace refinery::test

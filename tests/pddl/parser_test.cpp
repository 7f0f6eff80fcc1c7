#include <gtest/gtest.h>

#include <string>

#include "pddl_samples.h"
#include "refinery/error.h"
#include "refinery/pddl/task.h"

namespace refinery::pddl {
namespace {

using test::kTinyDomain;
using test::kTinyProblem;

/// The message of the PddlError that parsing throws (fails the test when none is thrown).
/// A problem that fits any domain named x.
const char* kEmptyProblem = "(define (problem p) (:domain x) (:init) (:goal (and)))";

std::string parseError(const std::string& domain, const std::string& problem = kEmptyProblem) {
  try {
    Task::fromStrings(domain, problem, "d.pddl", "p.pddl");
  } catch (const PddlError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no PddlError";
  return {};
}

TEST(PddlParser, ReadsTypesPredicatesActionsAndProblem) {
  const Task task = Task::fromStrings(kTinyDomain, kTinyProblem);
  EXPECT_EQ(task.domain().name, "tiny");
  EXPECT_EQ(task.domain().actions.size(), 3u);
  EXPECT_EQ(task.domain().predicates.size(), 4u);
  EXPECT_EQ(task.problem().init.size(), 3u);
  EXPECT_EQ(task.objectsOfType("room"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(task.objectsOfType("object").size(), 3u);
  EXPECT_EQ(task.typeOf("ball1"), "ball");
}

TEST(PddlParser, IsCaseInsensitiveAndSkipsComments) {
  const std::string domain = R"(
  (DEFINE (DOMAIN Tiny) ; comment (with parentheses
    (:PREDICATES (On ?X ?Y) (Clear ?X))
    (:ACTION Touch :PARAMETERS (?X) :PRECONDITION (Clear ?X) :EFFECT (NOT (Clear ?X))))
  )";
  const std::string problem =
      "(define (problem P) (:domain TINY) (:objects A B) (:init (CLEAR a)) (:goal (not (clear "
      "A))))";
  const Task task = Task::fromStrings(domain, problem);
  EXPECT_EQ(task.domain().name, "tiny");
  EXPECT_EQ(task.domain().actions[0].name, "touch");
  EXPECT_TRUE(task.hasInitFact("clear", {"a"}));
}

TEST(PddlParser, TypeHierarchyEitherAndConstants) {
  const std::string domain = R"(
  (define (domain t) (:requirements :typing)
    (:types truck airplane - vehicle vehicle place - object city)
    (:constants depot - place)
    (:predicates (at ?v - (either vehicle city) ?p - place))
    (:action stay :parameters (?v - vehicle) :precondition (at ?v depot) :effect (at ?v depot)))
  )";
  const std::string problem =
      "(define (problem p) (:domain t) (:objects t1 - truck a1 - airplane c - city x - place)"
      " (:init (at t1 depot)) (:goal (at t1 depot)))";
  const Task task = Task::fromStrings(domain, problem);
  EXPECT_EQ(task.objectsOfType("vehicle"), (std::vector<std::string>{"t1", "a1"}));
  EXPECT_EQ(task.objectsOfType(TypeRef{"vehicle", "city"}).size(), 3u);
  EXPECT_TRUE(task.objectHasType("depot", {"place"}));
  EXPECT_FALSE(task.objectHasType("c", {"vehicle"}));
}

TEST(PddlParser, ErrorsNameFileLineAndColumn) {
  // An unknown predicate in a precondition: line 3, column 45 is its '('.
  EXPECT_NE(parseError("(define (domain x)\n  (:predicates (p ?a))\n  (:action a :parameters (?a) "
                       ":precondition (q ?a) :effect (p ?a)))\n")
                .find("d.pddl:3:45: unknown predicate 'q'"),
            std::string::npos);
  EXPECT_NE(parseError("(define (domain x)\n  (:predicates (p ?a))\n  (:action a :parameters "
                       "(?a)\n    :precondition (q ?a) :effect (p ?a)))\n")
                .find("d.pddl:4:19: unknown predicate 'q'"),
            std::string::npos);
  // Unbalanced parentheses name the innermost '(' that is never closed.
  EXPECT_NE(parseError("(define (domain x)\n  (:predicates (p ?a)\n")
                .find("d.pddl:2:3: '(' is never closed"),
            std::string::npos);
  EXPECT_NE(parseError("(define (domain x)) )").find("d.pddl:1:21: unexpected ')'"),
            std::string::npos);
  // A wrong arity.
  EXPECT_NE(parseError("(define (domain x) (:predicates (p ?a))\n (:action a :parameters (?a ?b) "
                       ":effect (p ?a ?b)))")
                .find("d.pddl:2:41: predicate 'p' takes 1 argument(s), 2 given"),
            std::string::npos);
  // An unbound variable.
  EXPECT_NE(
      parseError(
          "(define (domain x) (:predicates (p ?a))\n(:action a :parameters (?a) :effect (p ?b)))")
          .find("d.pddl:2:37: variable ?b is not bound here"),
      std::string::npos);
  // Problem errors name the problem file.
  EXPECT_NE(parseError(kTinyDomain,
                       "(define (problem p) (:domain tiny) (:objects a - room)\n (:init (at-robby "
                       "b)) (:goal (free)))")
                .find("p.pddl:2:9: unknown object 'b'"),
            std::string::npos);
  EXPECT_NE(parseError(
                kTinyDomain,
                "(define (problem p) (:domain tiny)\n   (:objects a - rom) (:init) (:goal (free)))")
                .find("p.pddl:2:14: unknown type 'rom'"),
            std::string::npos);
  EXPECT_NE(parseError(kTinyDomain, "(define (problem p) (:domain tiny) (:init)\n)")
                .find("p.pddl:1:1: the problem has no (:goal"),
            std::string::npos);
}

TEST(PddlParser, RefusesUnsupportedRequirementsByName) {
  const std::string message = parseError(
      "(define (domain x)\n  (:requirements :strips :durative-actions)\n  (:predicates (p)))");
  EXPECT_NE(message.find("d.pddl:2:26: requirement :durative-actions is not supported"),
            std::string::npos)
      << message;
  EXPECT_NE(parseError("(define (domain x) (:requirements :fluents) (:predicates (p)))")
                .find("requirement :fluents is not supported"),
            std::string::npos);
  EXPECT_NE(parseError("(define (domain x) (:predicates (p))\n (:derived (p) (p)))")
                .find("d.pddl:2:3: :derived predicates are not supported"),
            std::string::npos);
  EXPECT_NE(parseError("(define (domain x) (:functions (f)) (:predicates (p))\n (:action a "
                       ":parameters () :effect (assign (f) 1)))")
                .find("d.pddl:2:37: numeric effect 'assign' is not supported"),
            std::string::npos);
}

TEST(PddlParser, AddsInitFactsAndObjectsProgrammatically) {
  Task task = Task::fromStrings(test::kManipulationDomain, test::kManipulationProblem);
  task.addInitFact("(obstructs can2 gp_can1 can1)");
  EXPECT_TRUE(task.hasInitFact("obstructs", {"can2", "gp_can1", "can1"}));
  task.addInitFact("OBSTRUCTS", {"can2", "gp_can1", "can1"});  // no duplicate
  EXPECT_EQ(task.problem().init.size(), 7u);
  task.addObject("can3", "obj");
  task.addInitFact("at", {"can3", "table"});
  EXPECT_THROW(task.addInitFact("obstructs", {"can2", "gp_can1"}), PddlError);
  EXPECT_THROW(task.addInitFact("(nothing can1)"), PddlError);
  // Which facts the domain could be told, before adding them (case as PDDL folds it).
  EXPECT_TRUE(task.declaresPredicateOf("(Obstructs can2 gp_can1 can1)"));
  EXPECT_FALSE(task.declaresPredicateOf("(nothing can1)"));
  EXPECT_THROW(task.declaresPredicateOf("obstructs can2"), PddlError);
  EXPECT_THROW(task.addInitFact("at", {"can9", "table"}), PddlError);
  EXPECT_THROW(task.addObject("can3", "obj"), PddlError);
  EXPECT_THROW(task.addObject("can4", "nothing"), PddlError);
}

TEST(PddlParser, PrintsParseableDomainAndProblem) {
  Task task = Task::fromStrings(test::kManipulationDomain, test::kManipulationProblem);
  task.addInitFact("(obstructs can2 gp_can1 can1)");
  const Task again = Task::fromStrings(task.domainText(), task.problemText());
  EXPECT_EQ(again.domainText(), task.domainText());
  EXPECT_EQ(again.problemText(), task.problemText());
  EXPECT_TRUE(again.hasInitFact("obstructs", {"can2", "gp_can1", "can1"}));
  EXPECT_EQ(again.domain().actions.size(), 2u);
  EXPECT_NE(task.domainText().find("(forall (?o - obj) (not (obstructs ?o ?g ?t)))"),
            std::string::npos);
}

}  // namespace
}  // namespace refinery::pddl

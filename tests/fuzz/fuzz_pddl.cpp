// libFuzzer target: the PDDL parser, domain and problem. An input holding the line
// ";;;; problem" is a domain, then a problem; without it the input is parsed as a domain
// (with a fixed little problem) and as a problem (of a fixed little domain).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "refinery/pddl/task.h"

namespace {

const char* const kSeparator = "\n;;;; problem\n";

const char* const kDomain =
    "(define (domain tiny) (:requirements :strips :typing) (:types room)\n"
    " (:predicates (at-robby ?r - room) (connected ?a ?b - room) (free))\n"
    " (:action move :parameters (?from ?to - room)\n"
    "  :precondition (and (at-robby ?from) (connected ?from ?to))\n"
    "  :effect (and (at-robby ?to) (not (at-robby ?from)))))\n";

const char* const kProblem =
    "(define (problem p) (:domain tiny) (:objects a b - room)\n"
    " (:init (at-robby a) (connected a b)) (:goal (at-robby b)))\n";

void parse(const std::string& domain, const std::string& problem) {
  refinery::fuzz::expectOnlyRefineryErrors(
      [&] { refinery::pddl::Task::fromStrings(domain, problem, "domain.pddl", "problem.pddl"); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto at = input.find(kSeparator);
  if (at != std::string::npos) {
    parse(input.substr(0, at), input.substr(at + std::string(kSeparator).size()));
  } else {
    parse(input, kProblem);
    parse(kDomain, input);
  }
  return 0;
}

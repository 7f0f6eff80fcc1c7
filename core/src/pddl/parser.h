#pragma once
// The PDDL parser proper: S-expressions to the typed syntax tree, with checks of names,
// arities and variables. Task runs the checks that need both parts.

#include <string>

#include "refinery/pddl/ast.h"

namespace refinery::pddl::detail {

Domain parseDomain(const std::string& text, const std::string& file);
Problem parseProblem(const std::string& text, const std::string& file);
/// One ground atom such as "(on a b)", for Task::addInitFact.
Atom parseAtomText(const std::string& text, const std::string& file);

/// Throws PddlError naming `where` when `requirement` is not one the planner supports.
void checkRequirement(const std::string& requirement, const Location& where);

}  // namespace refinery::pddl::detail

#pragma once
/// @file
/// Private to the grounder: phase 2, exact instantiation of what phase 1 reached. Static
/// atoms, equality and quantifiers are evaluated away, the remaining formulas are brought
/// to DNF (clauses.h), and each precondition clause becomes an operator.

#include "ff_task/grounding.h"
#include "ff_task/lifted_task.h"
#include "ff_task/reachability.h"

namespace refinery::pddl::ff_detail {

/// The ground task: the atoms `reached` found (static ones compiled away), an operator
/// per reached binding and precondition clause, and the goal (with a goal atom and
/// goal operators when it is a disjunction).
GroundTask instantiate(LiftedTask& lifted, Reachability& reached);

}  // namespace refinery::pddl::ff_detail

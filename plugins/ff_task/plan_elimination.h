#pragma once
/// @file
/// Plan post-processing: a plan found by a greedy search often holds detours (an object
/// put down and picked up again, two base motions in a row). In TAMP every action removed
/// is one refinement less: fewer samples, motion-planner calls and chances to fail.
///
/// Three rewrites, repeated until none applies; each keeps the plan valid and reaching
/// the goal, and none makes it longer:
///  - cycles: a stretch of the plan that comes back to a state it left is cut out;
///  - shortcuts: a stretch of two or three actions whose end state one operator reaches
///    from its start state is replaced by that operator (move a->b, move b->c: move a->c);
///  - greedy action elimination (Fink and Yang 1992; Nakhost and Müller 2010): an action
///    is removed, with the later actions that then no longer apply, when the rest still
///    reaches the goal.

#include <cstddef>
#include <functional>
#include <vector>

#include "ff_task/grounding.h"

namespace refinery::pddl {

/// The operators applicable in a state, into the vector (the search's successor
/// generator).
using ApplicableOperators = std::function<void(const State&, std::vector<std::size_t>&)>;

/// `plan` (operator indices into task.operators, valid from the initial state to the
/// goal) after the rewrites above. `plan` must be valid.
std::vector<std::size_t> shortenPlan(const GroundTask& task, std::vector<std::size_t> plan,
                                     const ApplicableOperators& applicable);

}  // namespace refinery::pddl

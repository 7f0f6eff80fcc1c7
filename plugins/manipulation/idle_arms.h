#pragma once
// The idle arm in the way: when a grasp or putdown of a two-armed robot fails because the
// working arm (or what it holds) meets another arm (or what that one holds), or a base
// motion fails because an arm (or what it holds) meets something (unless the next step
// uses that arm while it holds its object), that arm moves back to its posture at the
// start and the operator is tried again from there; if it is still in the way (or was home
// already) and holds nothing, it tucks (the domain's base_motion_arms free state, when set)
// and the operator is tried once more. Private to the pick-place operators.

#include <map>
#include <string>
#include <vector>

#include "manipulation/operators.h"

namespace refinery::detail {

/// The arms other than `working` that a failure's contacts name against `working` or its
/// held object: their links, or the objects they hold. Without a working arm (a base
/// motion), every arm a contact names.
std::vector<const ArmInfo*> idleArmsInTheWay(const CollisionReport& report, const ArmInfo* working,
                                             const GeometricState& state,
                                             const std::vector<ArmInfo>& arms);

/// Of `idle`, the arms that go home before a base motion is tried again: all but `next`
/// (the arm the step after the base motion uses) while it holds something in `state`, as
/// it carries that object on to where the plan puts it down. Empty, `next` goes home too:
/// its next grasp starts with a transit anyway.
std::vector<const ArmInfo*> armsToClear(std::vector<const ArmInfo*> idle, const ArmInfo* next,
                                        const GeometricState& state);

/// Runs `op` from `start`; when it fails with an idle arm in the way, moves each such arm
/// to where it is in `home` (its posture at the problem's start) and runs `op` again from
/// there; when that fails with an empty idle arm in the way too (or every such arm was home
/// already), moves it to its tuck state (OperatorSettings::tuck_states; none set: no second
/// try) and runs `op` once more. `working` is the arm `op` moves (null: a base motion);
/// `next` the arm of the step after a base motion (null: none; see armsToClear). The result
/// counts the work of every attempt and starts with the arms' motions (phase "clear"). An
/// arm that cannot get to its posture ends the tries: the failure before stands.
OperatorResult applyClearingIdleArms(ManipulationPlan::Operator& op, const ArmInfo* working,
                                     const ArmInfo* next, const GeometricState& start,
                                     const GeometricState& home,
                                     const std::vector<PlanParameter>& values,
                                     ManipulationResources& res,
                                     std::map<std::string, std::string>& attached);

}  // namespace refinery::detail

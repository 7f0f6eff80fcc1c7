#pragma once
/// @file
/// The browser replay of one motion query (`refinery motion --html`): the scene, the robot at
/// its start, and the planned path as one timed piece, in the same page as a run's replay
/// (pictures/replay/replay_page.h, docs/viewer.md).

#include <string>

#include "motion/motion_query.h"

namespace refinery::app {

/// The page of `answer`, planned for `resolved` (`query` names the URDF, whose visual
/// geometry the page draws). An unsolved query shows its start state.
std::string renderMotionReplay(const MotionQuery& query, const ResolvedQuery& resolved,
                               const MotionAnswer& answer);

}  // namespace refinery::app

#pragma once
// Short paths for a planar base (an SE2 group space): connections that drive straight in
// x, y between two poses and turn where the footprint allows it, and shortcutting with them.
//
// Why: OMPL's shortcutting only tries the straight SE2 interpolation, which turns while it
// drives; next to a table a robot with its arms out often cannot do that, so a path the
// planner found far away (pr2_lite's base may roam +-10 m) kept a 10 m detour for a
// 0.9 m move. Turning on the spot before or after the drive usually fits.

#include <limits>
#include <optional>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

namespace refinery::detail {

/// x,y distance driven along an SE2 path (metres), and the turning (radians).
double baseTranslation(const ompl::geometric::PathGeometric& path);
double baseRotation(const ompl::geometric::PathGeometric& path);

/// The first free connection from a to b, as a path from a to b (checked with
/// si->checkMotion, i.e. at the motion validator's current step), trying in order: the
/// straight SE2 motion; drive, then turn on the spot at b; turn at a, then drive; turn at a
/// to face the drive (forwards or backwards, whichever turns less), drive, turn at b.
/// Every one of them drives the straight x,y line. Connections that cost (see
/// shortcutBase) `max_cost` or more are not tried. nullopt when none is free.
std::optional<ompl::geometric::PathGeometric> connectBase(
    const ompl::base::SpaceInformationPtr& si, const ompl::base::State* a,
    const ompl::base::State* b, double max_cost = std::numeric_limits<double>::infinity());

/// Shortens `path` (an SE2 path from its first to its last state, both kept) with
/// connectBase: first between its ends, then from each waypoint to the one after next,
/// then up to `attempts` times between two random points along it (stopping after 10 in a
/// row that shorten nothing). A connection
/// replaces the stretch it spans when it costs less: x,y metres + 0.1 x radians turned (a
/// turn counts as the motion of a point 10 cm from the axis, so driving dominates and
/// needless turning still costs). Reproducible from `rng`'s seed.
void shortcutBase(const ompl::base::SpaceInformationPtr& si, ompl::geometric::PathGeometric& path,
                  ompl::RNG& rng, int attempts, const ompl::base::PlannerTerminationCondition& ptc);

}  // namespace refinery::detail

#include "pictures/replay/replay_density.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "pictures/density_plot.h"
#include "refinery/error.h"
#include "refinery/plan_steps.h"
#include "refinery/scene.h"

namespace refinery::app::detail::replay {

namespace {

/// The height a heat-map over world point `p` lies at: the highest table top under it, or
/// the floor.
double surfaceUnder(const Scene& scene, const Eigen::Vector3d& p) {
  double z = 0.0;
  for (const auto& body : scene.bodies()) {
    if (body.kind != BodyKind::Table || !body.surface) continue;
    const Pose top = body.pose * body.surface->origin;
    const Eigen::Vector3d local = top.inverse() * p;
    if (std::abs(local.x()) <= 0.5 * body.surface->size.x() &&
        std::abs(local.y()) <= 0.5 * body.surface->size.y())
      z = std::max(z, top.translation().z());
  }
  return z;
}

std::vector<double> asArray(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

}  // namespace

nlohmann::json learnedDensities(Pipeline& pipeline, const DomainProblem& problem,
                                std::uint64_t seed, Deadline deadline, int cells) {
  nlohmann::json out = nlohmann::json::array();
  bool any_learned = false;
  for (const auto& [type, sampler] : pipeline.samplers())
    any_learned = any_learned || dynamic_cast<LearnableSampler*>(sampler) != nullptr;
  if (!any_learned) return out;
  FirstPlan first;
  try {
    first = pipeline.bindFirstPlan(problem, seed, deadline);
  } catch (const Error&) {
    return out;  // no symbolic plan: nothing to lay a density on
  }
  BoundPlan& plan = *first.bound;
  const auto& params = plan.parameters();
  Rng rng = Rng(seed).fork("plot");  // what plot-sampler draws, so the two pictures agree
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (!params[p].fixed) plan.sample(static_cast<int>(p), rng);
  }
  std::set<std::string> done;
  for (std::size_t p = 0; p < params.size(); ++p) {
    const PlanParameter& parameter = params[p];
    if (parameter.fixed || !done.insert(parameter.type).second) continue;
    const auto found = pipeline.samplers().find(parameter.type);
    const auto* sampler = found == pipeline.samplers().end()
                              ? nullptr
                              : dynamic_cast<const LearnableSampler*>(found->second);
    if (sampler == nullptr || parameter.bounds.lower.size() < 2) continue;
    const SampleContext context = plan.sampleContext(static_cast<int>(p));
    const DensityGrid grid = evaluateDensity(*sampler, context, cells);
    const Bounds& b = context.bounds;
    const double z_mid = b.lower.size() >= 3 ? 0.5 * (b.lower[2] + b.upper[2]) : 0.0;
    Eigen::Vector3d origin = context.frame * Eigen::Vector3d(b.lower[0], b.lower[1], z_mid);
    const Eigen::Vector3d axis0 =
        context.frame.linear() * Eigen::Vector3d(b.upper[0] - b.lower[0], 0.0, 0.0);
    const Eigen::Vector3d axis1 =
        context.frame.linear() * Eigen::Vector3d(0.0, b.upper[1] - b.lower[1], 0.0);
    origin.z() = parameter.role == roles::kBase
                     ? 0.0
                     : surfaceUnder(*context.scene, origin + 0.5 * (axis0 + axis1));
    std::vector<double> values;
    for (Eigen::Index i = 0; i < grid.values.rows(); ++i) {
      for (Eigen::Index j = 0; j < grid.values.cols(); ++j)
        values.push_back(std::round(grid.values(i, j) * 1000.0) / 1000.0);
    }
    out.push_back({{"type", parameter.type},
                   {"parameter", parameter.name},
                   {"target", parameter.target},
                   {"role", parameter.role},
                   {"cells", {grid.values.rows(), grid.values.cols()}},
                   {"origin", asArray(origin)},
                   {"axis0", asArray(axis0)},
                   {"axis1", asArray(axis1)},
                   {"values", values}});
  }
  return out;
}

}  // namespace refinery::app::detail::replay

#include "pictures/replay/replay_data.h"

#include <algorithm>

#include "pictures/replay/replay_geometry.h"
#include "pictures/replay/replay_motion.h"
#include "refinery/error.h"
#include "refinery/scene.h"

namespace refinery::app {

namespace {

using detail::replay::base64;
using detail::replay::MeshPool;
using detail::replay::poseArray;

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string roleOf(const SceneBody& body, const PictureHints& hints) {
  switch (body.kind) {
    case BodyKind::Table: return "table";
    case BodyKind::Fixed: return "fixed";
    case BodyKind::Movable: break;
  }
  return contains(hints.goal_objects, body.name) ? "target" : "obstruction";
}

std::string regionKind(const SceneRegion& region, const PictureHints& hints) {
  if (contains(hints.goal_regions, region.name)) return "goal";
  // As the run picture: without named spare regions every other region is one.
  if (hints.spare_regions.empty() || contains(hints.spare_regions, region.name)) return "stash";
  return "other";
}

nlohmann::json sceneJson(const Scene& scene, const PictureHints& hints, MeshPool& meshes) {
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& body : scene.bodies()) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const auto& placed : body.shapes) {
      nlohmann::json shape = meshes.shape(placed);
      if (!shape.is_null()) shapes.push_back(std::move(shape));
    }
    bodies.push_back({{"name", body.name},
                      {"kind", toString(body.kind)},
                      {"role", roleOf(body, hints)},
                      {"pose", poseArray(body.pose)},
                      {"shapes", shapes}});
  }
  nlohmann::json regions = nlohmann::json::array();
  for (const auto& region : scene.regions()) {
    regions.push_back(
        {{"name", region.name},
         {"kind", regionKind(region, hints)},
         {"pose", poseArray(region.pose)},
         {"size", {region.size.x(), region.size.y()}},
         {"color", {region.color[0], region.color[1], region.color[2], region.color[3]}}});
  }
  return {{"bodies", bodies}, {"regions", regions}};
}

nlohmann::json sampleJson(const std::string& name, const std::string& type, const std::string& role,
                          const Eigen::Vector3d& at) {
  return {{"name", name}, {"type", type}, {"role", role}, {"position", {at.x(), at.y(), at.z()}}};
}

nlohmann::json samplesJson(const RunOutcome& outcome, const SampleRecorder* recorder) {
  nlohmann::json final_values = nlohmann::json::array();
  for (const auto& p : outcome.parameters) {
    if (p.fixed || !p.assigned) continue;
    final_values.push_back(sampleJson(p.name, p.type, p.role, worldPointOf(p, p.value.values)));
  }
  nlohmann::json rejected = nlohmann::json::array();
  if (recorder != nullptr) {
    for (const auto& r : recorder->rejected()) {
      nlohmann::json sample = sampleJson(r.name, r.type, r.role, r.position);
      sample["reason"] = r.reason;
      sample["plan"] = r.plan;
      rejected.push_back(std::move(sample));
    }
  }
  return {{"final", final_values}, {"rejected", rejected}};
}

template <typename T>
std::string buffer(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

}  // namespace

nlohmann::json replayJson(const ReplayInput& input) {
  const RunOutcome& outcome = *input.outcome;
  if (outcome.scene == nullptr || outcome.initial_state == nullptr)
    throw Error("cannot replay the run: it has no scene or initial state");
  MeshPool meshes;
  const nlohmann::json scene = sceneJson(*outcome.scene, input.hints, meshes);
  const std::vector<detail::replay::LinkDrawing> drawing =
      detail::replay::robotDrawing(*input.robot, input.urdf, meshes);
  std::vector<int> link_indices;
  nlohmann::json links = nlohmann::json::array();
  for (const auto& link : drawing) {
    link_indices.push_back(link.link);
    links.push_back({{"name", link.name}, {"visual", link.from_visual}, {"shapes", link.shapes}});
  }
  const detail::replay::ReplayFrames frames = detail::replay::sampleFrames(
      outcome, *input.robot, link_indices, input.limits, input.frame_dt);
  std::vector<float> times(frames.times.begin(), frames.times.end());
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& step : frames.steps)
    steps.push_back({{"action", step.action}, {"start", step.start}, {"end", step.end}});
  nlohmann::json plan = nlohmann::json::array();
  for (const auto& step : outcome.plan) plan.push_back(step.toString());

  return {{"format", 1},
          {"title", input.title},
          {"subtitle", input.subtitle},
          {"solved", outcome.solved},
          {"status", toString(outcome.status)},
          {"message", outcome.message},
          {"plan", plan},
          {"goal", {{"objects", input.hints.goal_objects}, {"regions", input.hints.goal_regions}}},
          {"scene", scene},
          {"robot", {{"name", input.robot->name()}, {"links", links}}},
          {"meshes", meshes.meshes()},
          {"frames",
           {{"count", frames.times.size()},
            {"times", buffer(times)},
            {"objects", frames.objects},
            {"link_poses", buffer(frames.link_poses)},
            {"object_poses", buffer(frames.object_poses)}}},
          {"steps", steps},
          {"samples", samplesJson(outcome, input.recorder)},
          {"densities", input.densities}};
}

}  // namespace refinery::app

#include "ompl_settings.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "planner_registry.h"
#include "refinery/config.h"
#include "refinery/error.h"

namespace refinery::detail {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// Builds the planner once on a throw-away 1-D space, so that a misspelt planner parameter
// or a value OMPL refuses is a config error now rather than a failure at the first plan.
void checkPlannerParams(const OmplSettings& settings, ConfigReader& reader) {
  if (settings.planner_params.empty()) return;
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  const ompl::base::PlannerPtr planner = makePlanner(settings.planner, si, 1);
  std::vector<std::string> known;
  planner->params().getParamNames(known);
  ConfigReader params = reader.childReader("planner_params");
  for (const auto& [key, value] : settings.planner_params) {
    if (!contains(known, key)) {
      params.failAt(key, "planner " + settings.planner + " has no parameter '" + key +
                             "' (its parameters: " + (known.empty() ? "none" : joined(known)) +
                             ")");
    }
    bool accepted = false;
    try {
      accepted = planner->params().setParam(key, value);
    } catch (const std::exception&) {
      accepted = false;  // OMPL converts with boost::lexical_cast, which throws
    }
    if (!accepted) {
      params.failAt(key, "planner " + settings.planner + " refuses the value '" + value + "'");
    }
  }
}

}  // namespace

OmplSettings parseOmplSettings(const YAML::Node& config, const PluginContext& context) {
  ConfigReader reader(config, context.config_file, context.key_path);
  reader.allow("plugin");
  OmplSettings s;

  s.planner = reader.get<std::string>("planner", s.planner);
  if (contains(projectionBasedPlanners(), s.planner)) {
    reader.failAt("planner", "planner '" + s.planner +
                                 "' is projection-based and aborts on an Eigen assertion with "
                                 "OMPL 1.5.2 and Eigen 3.4 (supported planners: " +
                                 joined(supportedPlanners()) + ")");
  }
  if (!contains(supportedPlanners(), s.planner)) {
    reader.failAt("planner", "unknown planner '" + s.planner +
                                 "' (supported planners: " + joined(supportedPlanners()) + ")");
  }

  const YAML::Node params = reader.child("planner_params");
  if (params.IsDefined() && !params.IsNull()) {
    if (!params.IsMap()) reader.failAt("planner_params", "expected a mapping of names to values");
    ConfigReader params_reader = reader.childReader("planner_params");
    for (const auto& item : params) {
      const std::string name = params_reader.keyText(item.first);
      if (!item.second.IsScalar()) params_reader.failAt(name, "expected a scalar value");
      s.planner_params[name] = item.second.Scalar();
    }
  }

  s.time_limit = reader.getPositive("time_limit", s.time_limit);
  s.max_checks = static_cast<std::size_t>(reader.getInt("max_checks", 0, 0, 1000000000000LL));
  s.resolution = reader.getPositive("resolution", s.resolution);
  s.search_resolution = reader.getPositive("search_resolution", s.search_resolution);
  if (reader.has("base_resolution"))
    s.base_resolution = reader.getPositive("base_resolution", s.resolution);
  s.direct_first = reader.get<bool>("direct_first", s.direct_first);
  s.simplify = reader.get<bool>("simplify", s.simplify);
  s.base_shortcuts = reader.get<bool>("base_shortcuts", s.base_shortcuts);
  s.smooth = reader.get<bool>("smooth", s.smooth);
  s.simplify_time = reader.getPositive("simplify_time", s.simplify_time, /*allow_zero=*/true);
  s.interpolate = reader.get<bool>("interpolate", s.interpolate);
  s.max_waypoints = static_cast<int>(reader.getInt("max_waypoints", s.max_waypoints, 2, 1000000));
  s.base_margin = reader.getPositive("base_margin", s.base_margin, /*allow_zero=*/true);
  if (reader.has("base_bounds")) {
    const auto bounds = reader.get<std::vector<double>>("base_bounds", {});
    if (bounds.size() != 4 ||
        !std::all_of(bounds.begin(), bounds.end(), [](double v) { return std::isfinite(v); })) {
      reader.failAt("base_bounds", "expected four finite numbers [xmin, xmax, ymin, ymax]");
    }
    if (!(bounds[0] < bounds[1]) || !(bounds[2] < bounds[3])) {
      reader.failAt("base_bounds", "needs xmin < xmax and ymin < ymax");
    }
    s.base_bounds = bounds;
  } else {
    reader.allow("base_bounds");
  }
  s.seed = reader.has("seed")
               ? static_cast<std::uint64_t>(reader.getInt("seed", 0, 0, 9007199254740991LL))
               : context.seed;
  reader.allow("seed");
  s.log_level =
      reader.getChoice("log_level", s.log_level, {"debug", "info", "warn", "error", "none"});
  reader.finish();
  checkPlannerParams(s, reader);
  return s;
}

}  // namespace refinery::detail

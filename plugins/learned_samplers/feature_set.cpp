#include "feature_set.h"

#include "refinery/error.h"

namespace refinery::learned {

namespace {

const FeatureEntry* findFeature(const std::string& name) {
  for (const auto& entry : featureTable()) {
    if (name == entry.name) return &entry;
  }
  return nullptr;
}

std::string validNames() {
  std::string out;
  for (const auto& entry : featureTable())
    out += (out.empty() ? "" : ", ") + std::string(entry.name);
  return out;
}

}  // namespace

FeatureSet FeatureSet::fromYaml(const YAML::Node& list, const std::string& file,
                                const std::string& key_path) {
  if (!list.IsSequence()) {
    throw ConfigError(nodeLocation(file, list) + ": " + key_path +
                      ": expected a list of feature names (valid features: " + validNames() + ")");
  }
  FeatureSet set;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node item = list[i];
    const std::string where = key_path + "[" + std::to_string(i) + "]";
    std::string name;
    YAML::Node settings;
    if (item.IsScalar()) {
      name = item.Scalar();
    } else if (item.IsMap() && item.size() == 1) {
      name = item.begin()->first.as<std::string>();
      settings = item.begin()->second;
    } else {
      throw ConfigError(nodeLocation(file, item) + ": " + where +
                        ": expected a feature name or {name: {settings}}");
    }
    const FeatureEntry* entry = findFeature(name);
    if (entry == nullptr) {
      throw ConfigError(nodeLocation(file, item) + ": " + where + ": unknown feature '" + name +
                        "' (valid features: " + validNames() + ")");
    }
    for (const auto& known : set.names_) {
      if (known == name) {
        throw ConfigError(nodeLocation(file, item) + ": " + where + ": feature '" + name +
                          "' is listed twice");
      }
    }
    ConfigReader reader(settings, file, where + "." + name);
    set.features_.push_back(entry->make(reader));
    reader.finish();
    set.names_.push_back(name);
  }
  return set;
}

FeatureSet FeatureSet::named(const std::vector<std::string>& names) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const auto& name : names) list.push_back(name);
  return fromYaml(list, "", "features");
}

int FeatureSet::size(int dimension) const {
  int n = 0;
  for (const auto& f : features_) n += f->size(dimension);
  return n;
}

bool FeatureSet::sizeDependsOnDimension() const {
  for (const auto& f : features_) {
    if (f->sizeDependsOnDimension()) return true;
  }
  return false;
}

void FeatureSet::evaluateInto(const FeatureContext& context, const Eigen::VectorXd& x,
                              Eigen::VectorXd& out) const {
  out.resize(size(context.dimension));
  FeaturePoint point;
  point.x = &x;
  point.world = worldPosition(context.sample->frame, x);
  int offset = 0;
  for (const auto& f : features_) {
    f->evaluate(context, point, out.data() + offset);
    offset += f->size(context.dimension);
  }
}

Eigen::VectorXd FeatureSet::evaluate(const FeatureContext& context,
                                     const Eigen::VectorXd& x) const {
  Eigen::VectorXd out;
  evaluateInto(context, x, out);
  return out;
}

}  // namespace refinery::learned

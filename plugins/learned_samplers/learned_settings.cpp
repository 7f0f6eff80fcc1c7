#include "learned_settings.h"

namespace refinery::learned {

std::vector<std::string> defaultFeatureNames() {
  return {"target_distance", "obstruction_distance", "obstruction_approach", "height"};
}

LearnedSettings readLearnedSettings(ConfigReader& reader) {
  LearnedSettings s;
  const YAML::Node features = reader.child("features");
  s.features = features.IsDefined() && !features.IsNull()
                   ? FeatureSet::fromYaml(features, reader.file(), reader.qualified("features"))
                   : FeatureSet::named(defaultFeatureNames());
  ConfigReader metropolis = reader.childReader("metropolis");
  s.metropolis.burn_in =
      static_cast<int>(metropolis.getInt("burn_in", s.metropolis.burn_in, 0, 1000000));
  s.metropolis.proposal_scale =
      metropolis.getPositive("proposal_scale", s.metropolis.proposal_scale);
  s.metropolis.thin = static_cast<int>(metropolis.getInt("thin", s.metropolis.thin, 1, 10000));
  metropolis.finish();
  s.expectation_samples =
      static_cast<int>(reader.getInt("expectation_samples", s.expectation_samples, 1, 100000));
  return s;
}

}  // namespace refinery::learned

// Registers the pick-place domain.
#include "pick_place/pick_place_domain.h"
#include "refinery/sdk/register.h"

namespace refinery {
extern const char* const kPickPlacePddl;           // pick_place.pddl, built in (CMakeLists.txt)
extern const char* const kPickPlaceFixedBasePddl;  // pick_place_fixed_base.pddl
}  // namespace refinery

namespace {

class PickPlaceDomainFactory final : public refinery::DomainFactory {
 public:
  std::string description() const override {
    return "pick and place with base motion, multi-object goals, obstruction facts "
           "(Srivastava et al. 2014)";
  }
  std::unique_ptr<refinery::Domain> create(const std::string& /*name*/, const YAML::Node& config,
                                           const refinery::PluginContext& context) const override {
    return std::make_unique<refinery::PickPlaceDomain>(
        config, context,
        refinery::BuiltinPddl{refinery::kPickPlacePddl, "pick_place.pddl (built in)",
                              refinery::kPickPlaceFixedBasePddl,
                              "pick_place_fixed_base.pddl (built in)"});
  }
};

}  // namespace

REFINERY_REGISTER_DOMAIN(PickPlaceDomainFactory, "pick_place")

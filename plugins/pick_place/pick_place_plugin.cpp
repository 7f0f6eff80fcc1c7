// The pick-place domain: the manipulation library (plugins/manipulation) with this
// domain's PDDL (pick_place.pddl, and pick_place_fixed_base.pddl for a robot without a
// base) and the operator of each of its actions.
#include "manipulation/manipulation_domain.h"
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
    return std::make_unique<refinery::ManipulationDomain>(
        config, context,
        refinery::BuiltinPddl{refinery::kPickPlacePddl, "pick_place.pddl (built in)",
                              refinery::kPickPlaceFixedBasePddl,
                              "pick_place_fixed_base.pddl (built in)"},
        refinery::ActionOperators{{"move-base", refinery::OperatorKind::MoveBase},
                                  {"grasp", refinery::OperatorKind::Grasp},
                                  {"putdown", refinery::OperatorKind::PutdownInRegion}});
  }
};

}  // namespace

REFINERY_REGISTER_DOMAIN(PickPlaceDomainFactory, "pick_place")

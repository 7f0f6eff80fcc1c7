// generateDisabledPairs with a test double collision world (one sphere per link), and the
// SRDF writer's round trip.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "refinery/collision_world.h"
#include "refinery/disabled_pairs.h"
#include "refinery/error.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/srdf.h"
#include "temp_files.h"

namespace refinery {
namespace {

// Each link with geometry is a sphere: centre at its first shape's origin, radius that of
// its first sphere shape. Allowed pairs follow the model, with overrides as in the plugins.
class SphereWorld : public CollisionWorld {
 public:
  explicit SphereWorld(std::shared_ptr<const RobotModel> model) : model_(std::move(model)) {
    RobotState state(model_);
    setRobotState(state);
  }
  void setRobotState(const RobotState& state) override {
    centres_.clear();
    const auto& links = model_->links();
    for (std::size_t i = 0; i < links.size(); ++i)
      if (!links[i].collision.empty())
        centres_[static_cast<int>(i)] =
            state.linkPose(static_cast<int>(i)) * links[i].collision[0].origin.translation();
  }
  void addObject(const std::string&, const std::vector<PlacedShape>&, const Pose&) override {
    throw Error("SphereWorld has no objects");
  }
  void removeObject(const std::string&) override {}
  bool hasObject(const std::string&) const override { return false; }
  void setObjectPose(const std::string&, const Pose&) override {}
  Pose objectPose(const std::string&) const override { return Pose::Identity(); }
  void attachObject(const std::string&, const std::string&, const Pose&) override {}
  void detachObject(const std::string&) override {}
  void setCollisionAllowed(const std::string& a, const std::string& b, bool allowed) override {
    overrides_[std::minmax(model_->linkIndex(a), model_->linkIndex(b))] = allowed;
    ++override_calls_;
  }
  bool inCollision(CollisionReport* report) override {
    bool any = false;
    for (auto a = centres_.begin(); a != centres_.end(); ++a) {
      for (auto b = std::next(a); b != centres_.end(); ++b) {
        if (!checked(a->first, b->first)) continue;
        if ((a->second - b->second).norm() >= radius(a->first) + radius(b->first)) continue;
        any = true;
        if (report == nullptr) return true;
        report->contacts.push_back({name(a->first), name(b->first), 0.0, a->second});
      }
    }
    return any;
  }
  double distance(const std::string&, const std::string&) override { return 0.0; }
  std::unique_ptr<CollisionWorld> clone() const override {
    return std::make_unique<SphereWorld>(model_);
  }
  int overrideCalls() const { return override_calls_; }
  bool overridden(const std::string& a, const std::string& b) const {
    const auto it = overrides_.find(std::minmax(model_->linkIndex(a), model_->linkIndex(b)));
    return it != overrides_.end() && !it->second;
  }

 private:
  bool checked(int a, int b) const {
    const auto it = overrides_.find(std::minmax(a, b));
    if (it != overrides_.end()) return !it->second;
    return model_->collisionAllowed(a, b);
  }
  double radius(int link) const {
    return model_->links()[static_cast<std::size_t>(link)].collision[0].shape.radius;
  }
  const std::string& name(int link) const {
    return model_->links()[static_cast<std::size_t>(link)].name;
  }

  std::shared_ptr<const RobotModel> model_;
  std::map<int, Eigen::Vector3d> centres_;
  std::map<std::pair<int, int>, bool> overrides_;
  int override_calls_ = 0;
};

// l1 and l2 sit on the base's origin (l2 touches the base at the default state: "Default");
// "far" is 5 m away ("Never" with everything); "swing" turns a sphere 1 m out and "post"
// sits there at the default state ("Default"); "post2" meets "swing" only sometimes (stays
// checked); "post3" just touches l2 at its default and overlaps it everywhere else
// ("Always").
const char* kUrdf = R"(<robot name="spheres">
  <link name="base"><collision><geometry><sphere radius="0.3"/></geometry></collision></link>
  <link name="l1"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="l2"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="far"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="swing"><collision><origin xyz="1 0 0"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <link name="post"><collision><origin xyz="1 0 0"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <link name="post2"><collision><origin xyz="1 0 0.6"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <link name="post3"><collision><origin xyz="0.30001 0 0"/><geometry><sphere radius="0.2"/></geometry></collision></link>
  <link name="frame_only"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><axis xyz="0 0 1"/></joint>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="far"/><origin xyz="5 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.1" effort="1" velocity="1"/></joint>
  <joint name="swing_joint" type="continuous"><parent link="base"/><child link="swing"/><axis xyz="0 0 1"/></joint>
  <joint name="post_joint" type="prismatic"><parent link="base"/><child link="post"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="post2_joint" type="prismatic"><parent link="base"/><child link="post2"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="post3_joint" type="prismatic"><parent link="l1"/><child link="post3"/>
    <axis xyz="-1 0 0"/><limit lower="0" upper="0.6" effort="1" velocity="1"/></joint>
  <joint name="frame_joint" type="fixed"><parent link="l2"/><child link="frame_only"/></joint>
</robot>)";

std::map<std::pair<std::string, std::string>, std::string> byPair(
    const std::vector<SrdfDisabledPair>& pairs) {
  std::map<std::pair<std::string, std::string>, std::string> out;
  for (const auto& p : pairs) out[std::minmax(p.link1, p.link2)] = p.reason;
  return out;
}

TEST(DisabledPairs, ClassifiesAdjacentDefaultAlwaysNever) {
  test::TempDir dir;
  const auto model = RobotModel::load(dir.write("spheres.urdf", kUrdf));
  SphereWorld world(model);
  Rng rng(7);
  DisabledPairCounts counts;
  const auto pairs = generateDisabledPairs(*model, world, 500, rng, &counts);
  const auto reasons = byPair(pairs);
  auto reason = [&](const char* a, const char* b) {
    const auto it = reasons.find(std::minmax(std::string(a), std::string(b)));
    return it == reasons.end() ? std::string("checked") : it->second;
  };
  EXPECT_EQ(reason("base", "l1"), "Adjacent");
  EXPECT_EQ(reason("l1", "l2"), "Adjacent");
  EXPECT_EQ(reason("base", "swing"), "Adjacent");
  EXPECT_EQ(reason("base", "l2"), "Default");
  EXPECT_EQ(reason("post3", "l2"), "Always");
  EXPECT_EQ(reason("far", "l2"), "Never");
  EXPECT_EQ(reason("far", "swing"), "Never");
  EXPECT_EQ(reason("post", "swing"), "Default");
  EXPECT_EQ(reason("post2", "swing"), "checked");
  // Links without geometry are left out.
  for (const auto& p : pairs) {
    EXPECT_NE(p.link1, "frame_only");
    EXPECT_NE(p.link2, "frame_only");
  }
  EXPECT_EQ(counts.adjacent + counts.in_default + counts.always + counts.never, pairs.size());
  EXPECT_EQ(counts.always, 1u);
  // Sorted by reason: all Adjacent first.
  EXPECT_EQ(pairs.front().reason, "Adjacent");
  EXPECT_EQ(pairs.back().reason, "Never");

  // The same seed gives the same pairs.
  Rng again(7);
  EXPECT_EQ(byPair(generateDisabledPairs(*model, world, 500, again)), reasons);
}

TEST(DisabledPairs, SrdfDisabledPairsAreCheckedDuringGenerationAndTheWrittenSrdfLoads) {
  test::TempDir dir;
  const auto urdf = dir.write("spheres.urdf", kUrdf);
  // The old SRDF disables post2-swing, which does collide sometimes: regenerating must not
  // keep it.
  dir.write("spheres.srdf", R"(<robot name="spheres">
    <group name="arm"><joint name="j1"/><joint name="j2"/></group>
    <disable_collisions link1="post2" link2="swing" reason="User"/></robot>)");
  const auto model = RobotModel::load(urdf);
  ASSERT_FALSE(model->collisionAllowed(model->linkIndex("post2"), model->linkIndex("swing")));
  SphereWorld world(model);
  Rng rng(3);
  const auto pairs = generateDisabledPairs(*model, world, 500, rng);
  EXPECT_EQ(byPair(pairs).count({"post2", "swing"}), 0u);
  EXPECT_GT(world.overrideCalls(), 0);
  EXPECT_FALSE(world.overridden("post2", "swing"));  // restored afterwards

  const SrdfDocument doc = srdfWithDisabledPairs(*model, pairs);
  EXPECT_EQ(doc.groups.size(), 1u);  // the rest of the SRDF is kept
  const auto out = dir.path() / "generated.srdf";
  writeSrdf(doc, out);
  RobotLoadOptions options;
  options.srdf = out;
  const auto reloaded = RobotModel::load(urdf, options);
  EXPECT_EQ(reloaded->disabledPairCount(), pairs.size());
  EXPECT_TRUE(reloaded->hasGroup("arm"));
  EXPECT_FALSE(reloaded->collisionAllowed(reloaded->linkIndex("far"), reloaded->linkIndex("l2")));
  EXPECT_TRUE(
      reloaded->collisionAllowed(reloaded->linkIndex("post2"), reloaded->linkIndex("swing")));
}

TEST(Srdf, WriteThenReadGivesTheSameDocument) {
  SrdfDocument doc;
  doc.robot_name = "r";
  doc.virtual_joints.push_back({"vj", "planar", "odom", "base", 0});
  SrdfGroup g;
  g.name = "arm";
  g.chains.emplace_back("base", "tip");
  g.joints = {"a", "b"};
  g.links = {"l"};
  g.subgroups = {"hand"};
  doc.groups.push_back(g);
  doc.group_states.push_back({"home", "arm", {{"a", {0.125}}, {"vj", {1, 2, 0.5}}}, 0});
  doc.end_effectors.push_back({"eef", "tip", "arm", "hand"});
  doc.passive_joints = {"vj"};
  doc.disabled_pairs.push_back({"x", "y", "Never"});
  const SrdfDocument back = parseSrdf(toSrdfXml(doc), "memory.srdf");
  EXPECT_EQ(back.robot_name, "r");
  ASSERT_EQ(back.virtual_joints.size(), 1u);
  EXPECT_EQ(back.virtual_joints[0].type, "planar");
  ASSERT_EQ(back.groups.size(), 1u);
  EXPECT_EQ(back.groups[0].chains, g.chains);
  EXPECT_EQ(back.groups[0].joints, g.joints);
  EXPECT_EQ(back.groups[0].links, g.links);
  EXPECT_EQ(back.groups[0].subgroups, g.subgroups);
  ASSERT_EQ(back.group_states.size(), 1u);
  EXPECT_EQ(back.group_states[0].joint_values, doc.group_states[0].joint_values);
  ASSERT_EQ(back.end_effectors.size(), 1u);
  EXPECT_EQ(back.end_effectors[0].parent_group, "arm");
  EXPECT_EQ(back.end_effectors[0].group, "hand");
  EXPECT_EQ(back.passive_joints, doc.passive_joints);
  ASSERT_EQ(back.disabled_pairs.size(), 1u);
  EXPECT_EQ(back.disabled_pairs[0].reason, "Never");
  EXPECT_THROW(writeSrdf(doc, "/nonexistent/folder/out.srdf"), Error);
}

}  // namespace
}  // namespace refinery

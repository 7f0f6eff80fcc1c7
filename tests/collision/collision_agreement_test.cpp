// Bullet and FCL agree: random robot states against the paper's table scene get the same
// in-collision verdict from both. Disagreements are tolerated only inside a thin band (the
// colliding backend's deepest contact is shallower than kBand: Bullet rounds edges by its
// 1 mm margin); outside it there must be none.
#include <gtest/gtest.h>

#include <sstream>

#include "plugin_worlds.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "test_robots.h"

namespace refinery {
namespace {

constexpr double kBand = 2e-3;

double deepest(const CollisionReport& report) {
  double d = 0.0;
  for (const auto& c : report.contacts) d = std::max(d, c.depth);
  return d;
}

struct Tally {
  int colliding = 0;
  int free = 0;
  int in_band = 0;
  int outside = 0;
  int table_contacts = 0;  ///< both report the robot touching the table
  std::string examples;
};

Tally crossCheck(const std::shared_ptr<const RobotModel>& robot, int samples, std::uint64_t seed) {
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  SceneState scene_state(scene);
  auto bullet = test::makePluginWorld("bullet", robot);
  auto fcl = test::makePluginWorld("fcl", robot);
  populateCollisionWorld(scene_state, *bullet);
  populateCollisionWorld(scene_state, *fcl);
  Rng rng(seed);
  RobotState state(robot);
  scene->applyRobotInit(state);
  Tally t;
  CollisionReport rb;
  CollisionReport rf;
  for (int i = 0; i < samples; ++i) {
    state.setPositions(test::randomPositions(*robot, rng));
    bullet->setRobotState(state);
    fcl->setRobotState(state);
    const bool b = bullet->inCollision(&rb);
    const bool f = fcl->inCollision(&rf);
    // The early-exit path must give the same verdict as the full report.
    EXPECT_EQ(b, bullet->inCollision());
    EXPECT_EQ(f, fcl->inCollision());
    if (b && f) ++t.colliding;
    if (rb.involves("table") && rf.involves("table")) ++t.table_contacts;
    if (!b && !f) ++t.free;
    if (b == f) continue;
    const double depth = b ? deepest(rb) : deepest(rf);
    if (depth <= kBand) {
      ++t.in_band;
    } else {
      ++t.outside;
      std::ostringstream os;
      const CollisionReport& r = b ? rb : rf;
      os << "\n  sample " << i << ": only " << (b ? "bullet" : "fcl") << " collides, e.g. "
         << r.contacts.front().body_a << "/" << r.contacts.front().body_b << " depth " << depth;
      t.examples += os.str();
    }
  }
  return t;
}

void expectAgreement(const Tally& t, int samples) {
  ::testing::Test::RecordProperty("colliding", t.colliding);
  ::testing::Test::RecordProperty("free", t.free);
  ::testing::Test::RecordProperty("disagreements_in_band", t.in_band);
  std::cout << "both collide " << t.colliding << " (" << t.table_contacts
            << " with the table), both free " << t.free << ", disagree within " << kBand * 1e3
            << " mm " << t.in_band << ", disagree outside " << t.outside << " (of " << samples
            << ")\n";
  EXPECT_EQ(t.outside, 0) << t.examples;
  // Meaningful only with both verdicts well represented.
  EXPECT_GT(t.colliding, samples / 10);
  EXPECT_GT(t.free, samples / 10);
  EXPECT_GT(t.table_contacts, samples / 50);
}

TEST(CollisionAgreement, Pr2LiteAgainstThePaperTable) {
  const auto urdf = test::pr2LiteUrdf();
  if (!std::filesystem::exists(urdf)) GTEST_SKIP() << "no " << urdf;
  const int samples = 2000;
  expectAgreement(crossCheck(RobotModel::load(urdf), samples, 20261213), samples);
}

TEST(CollisionAgreement, RealPr2MeshesAgainstThePaperTable) {
  REFINERY_REQUIRE_SHARED_DATA();
  const int samples = 300;
  expectAgreement(crossCheck(RobotModel::load(test::realPr2Urdf()), samples, 7), samples);
}

}  // namespace
}  // namespace refinery

// `refinery plan` end to end: the executable, the plugin loader and the ff plugin.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "../support/run_command.h"
#include "../support/test_support.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  return test::readTextFile(path);
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

fs::path scratch(const std::string& name) {
  return test::scratchDir("cli-plan", name);
}

/// The must-show domains: each problem is solved through `refinery plan --out`, and the
/// written plan passes the validator.
class CliPlanDomain : public ::testing::TestWithParam<std::string> {};

TEST_P(CliPlanDomain, EveryProblemSolvedWithAValidPlan) {
  REFINERY_REQUIRE_SHARED_DATA();
  const fs::path dir = test::sharedDataDir() / "pddl" / GetParam();
  const fs::path out_dir = scratch(GetParam());
  for (int i = 1; i <= 8; ++i) {
    const fs::path problem = dir / ("p0" + std::to_string(i) + ".pddl");
    const fs::path out = out_dir / ("plan" + std::to_string(i) + ".txt");
    const auto r =
        test::runCommand(quoted(test::cliPath()) + " plan " + quoted(dir / "domain.pddl") + " " +
                         quoted(problem) + " --time-limit 30 --out " + quoted(out));
    ASSERT_EQ(r.exit_code, 0) << problem << "\n" << r.output;
    const std::string text = readFile(out);
    EXPECT_NE(text.find("; cost = "), std::string::npos);
    EXPECT_EQ(text, r.output);  // the file holds what was printed
    const pddl::Task task = pddl::Task::fromFiles(dir / "domain.pddl", problem);
    const pddl::PlanValidation check =
        pddl::validatePlan(task, pddl::parsePlan(text, out.string()));
    EXPECT_TRUE(check.valid) << problem << ": " << check.message;
  }
  fs::remove_all(out_dir);
}

INSTANTIATE_TEST_SUITE_P(MustShow, CliPlanDomain,
                         ::testing::Values("gripper", "blocksworld", "logistics", "depots",
                                           "rovers", "satellite", "miconic-strips"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

class CliPlan : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  test::CommandResult plan(const std::string& args) {
    return test::runCommand(quoted(test::cliPath()) + " plan " + args);
  }
  fs::path dir_;
};

const char* kDomain = R"(
(define (domain hand) (:requirements :strips)
  (:predicates (free) (has ?b) (done ?b))
  (:action take :parameters (?b) :precondition (free) :effect (and (has ?b) (not (free))))
  (:action put :parameters (?b) :precondition (has ?b) :effect (and (done ?b) (free) (not (has ?b))))
  (:action finish :parameters (?b) :precondition (has ?b) :effect (done ?b)))
)";

TEST_F(CliPlan, PrintsJson) {
  const auto d = write("d.pddl", kDomain);
  const auto p = write("p.pddl",
                       "(define (problem p) (:domain hand) (:objects x y) (:init (free)) (:goal "
                       "(and (done x) (done y))))");
  const auto r = plan(quoted(d) + " " + quoted(p) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_EQ(j["plan"].size(), j["cost"].get<double>());
  EXPECT_GT(j["stats"]["evaluated"].get<int>(), 0);
  EXPECT_TRUE(j["stats"].contains("time_s"));
}

TEST_F(CliPlan, UnsolvableExitsOne) {
  const auto d = write("d.pddl", kDomain);
  // Nothing can be taken without (free): the relaxed goal is unreachable.
  const auto p =
      write("p.pddl", "(define (problem p) (:domain hand) (:objects x) (:init) (:goal (done x)))");
  const auto r = plan(quoted(d) + " " + quoted(p));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("unsolvable"), std::string::npos) << r.output;
  const auto j = nlohmann::json::parse(plan(quoted(d) + " " + quoted(p) + " --json").output);
  EXPECT_EQ(j["status"], "unsolvable");
  const auto out = dir_ / "plan.txt";
  EXPECT_EQ(plan(quoted(d) + " " + quoted(p) + " --out " + quoted(out)).exit_code, 1);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliPlan, MalformedDomainExitsTwoWithFileLineColumn) {
  const auto d = write("bad.pddl",
                       "(define (domain hand)\n  (:predicates (free))\n  (:action take :parameters "
                       "(?b)\n     :precondition (fre) :effect (free)))\n");
  const auto p = write("p.pddl", "(define (problem p) (:domain hand) (:init) (:goal (free)))");
  const auto r = plan(quoted(d) + " " + quoted(p));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(d.string() + ":4:20: unknown predicate 'fre'"), std::string::npos)
      << r.output;
}

TEST_F(CliPlan, BadPlannerOrMissingFileExitsTwo) {
  const auto d = write("d.pddl", kDomain);
  const auto p = write(
      "p.pddl", "(define (problem p) (:domain hand) (:objects x) (:init (free)) (:goal (done x)))");
  EXPECT_EQ(plan(quoted(d) + " " + quoted(p) + " --planner nonexistent").exit_code, 2);
  EXPECT_EQ(plan(quoted(d) + " " + quoted(dir_ / "missing.pddl")).exit_code, 2);
  EXPECT_EQ(plan(quoted(d)).exit_code, 2);
}

// --settings passes the planner its settings, as plugins.task_planner in a run config
// does; a key the planner does not know, or text that is no map, is exit 2 naming it.
TEST_F(CliPlan, SettingsReachThePlannerAndBadOnesExitTwo) {
  const auto d = write("d.pddl", kDomain);
  const auto p = write("p.pddl",
                       "(define (problem p) (:domain hand) (:objects x y) (:init (free)) (:goal "
                       "(and (done x) (done y))))");
  const std::string files = quoted(d) + " " + quoted(p);
  EXPECT_EQ(plan(files + " --settings '{ehc: false, shorten_plan: false}'").exit_code, 0);
  const auto unknown = plan(files + " --settings '{ehc_typo: 1}'");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("ehc_typo"), std::string::npos) << unknown.output;
  const auto both_off = plan(files + " --settings '{ehc: false, fallback: false}'");
  EXPECT_EQ(both_off.exit_code, 2) << both_off.output;
  const auto not_map = plan(files + " --settings '[1, 2]'");
  EXPECT_EQ(not_map.exit_code, 2) << not_map.output;
  EXPECT_NE(not_map.output.find("--settings: expected a YAML map"), std::string::npos)
      << not_map.output;
}

TEST_F(CliPlan, OutReplacesTheFileAtomically) {
  const auto d = write("d.pddl", kDomain);
  const auto p = write(
      "p.pddl", "(define (problem p) (:domain hand) (:objects x) (:init (free)) (:goal (done x)))");
  const auto out = write("plan.txt", "old contents\n");
  const auto r = plan(quoted(d) + " " + quoted(p) + " --out " + quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readFile(out), r.output);
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 3u);  // d, p and the plan: no temporary file left behind
}

}  // namespace
}  // namespace refinery

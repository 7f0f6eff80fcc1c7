// The ff and external task-planner plugins, created through the PluginLoader.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "../support/test_support.h"
#include "pddl_samples.h"
#include "plugin_support.h"
#include "refinery/error.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"
#include "refinery/plugin_loader.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

PluginPtr<TaskPlanner> makePlanner(const std::string& name, const std::string& yaml) {
  PluginLoader loader(test::buildTreePlugins());
  PluginContext context;
  context.config_file = "test.yaml";
  context.key_path = "plugins.task_planner";
  return loader.create<TaskPlanner>(name, YAML::Load(yaml), context);
}

const pddl::Task& tiny() {
  static const pddl::Task task = pddl::Task::fromStrings(test::kTinyDomain, test::kTinyProblem);
  return task;
}

/// A folder for the test's files, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    path_ = fs::temp_directory_path() /
            ("refinery-pddl-test-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  /// An executable shell script.
  fs::path script(const std::string& name, const std::string& body) const {
    const fs::path file = path_ / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(file, fs::perms::owner_all);
    return file;
  }

 private:
  fs::path path_;
};

TEST(FfPlugin, SolvesAndValidatesItsSettings) {
  auto planner = makePlanner("ff", "{ehc: false, time_limit: 5}");
  const TaskPlanResult r = planner->plan(tiny(), Deadline::in(10));
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_TRUE(pddl::validatePlan(tiny(), r.plan).valid);
  try {
    makePlanner("ff", "{ehc: true,\n  helpfull: true}");
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("test.yaml:2"), std::string::npos) << message;
    EXPECT_NE(message.find("helpfull"), std::string::npos) << message;
    EXPECT_NE(message.find("ehc_plateau_limit"), std::string::npos) << message;  // valid keys
  }
  EXPECT_THROW(makePlanner("ff", "{ehc: maybe}"), ConfigError);
  EXPECT_THROW(makePlanner("ff", "{ehc: false, fallback: false}"), ConfigError);
}

TEST(ExternalPlugin, DrivesTheRefineryCliAsItsPlanner) {
  auto planner = makePlanner(
      "external", "{command: '{planner} plan {domain} {problem} --out {plan}', planner: '" +
                      test::cliPath().string() + "'}");
  pddl::Task task = pddl::Task::fromStrings(test::kManipulationDomain, test::kManipulationProblem);
  task.addInitFact("(obstructs can2 gp_can1 can1)");  // the learned fact reaches the files
  const TaskPlanResult r = planner->plan(task, Deadline::in(20));
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_GE(r.plan.size(), 4u);
  EXPECT_EQ(r.plan.front().arguments.front(), "can2");
  EXPECT_TRUE(pddl::validatePlan(task, r.plan).valid);
  EXPECT_DOUBLE_EQ(r.cost, static_cast<double>(r.plan.size()));
}

TEST(ExternalPlugin, SolvesAnIpcProblemThroughTheCli) {
  REFINERY_REQUIRE_SHARED_DATA();
  auto planner = makePlanner(
      "external", "{command: '{planner} plan {domain} {problem} --out {plan}', planner: '" +
                      test::cliPath().string() + "'}");
  const auto dir = test::sharedDataDir() / "pddl" / "logistics";
  const pddl::Task task = pddl::Task::fromFiles(dir / "domain.pddl", dir / "p03.pddl");
  const TaskPlanResult r = planner->plan(task, Deadline::in(20));
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_TRUE(pddl::validatePlan(task, r.plan).valid);
}

TEST(ExternalPlugin, ReportsUnsolvableFromTheExitCode) {
  auto planner = makePlanner(
      "external", "{command: '{planner} plan {domain} {problem} --out {plan}', planner: '" +
                      test::cliPath().string() + "'}");
  const pddl::Task task = pddl::Task::fromStrings(
      test::kTinyDomain,
      "(define (problem p) (:domain tiny) (:objects a b - room ball1 - ball)"
      " (:init (at-robby a) (at ball1 a)) (:goal (at ball1 b)))");
  const TaskPlanResult r = planner->plan(task, Deadline::in(20));
  EXPECT_EQ(r.status, TaskPlanStatus::Unsolvable) << r.message;
}

TEST(ExternalPlugin, AnInvalidPlanIsAnErrorWithTheValidatorsMessage) {
  const ScratchDir dir;
  // Arguments: domain problem plan. Writes a plan whose first step is not applicable.
  const fs::path planner = dir.script("odd dir; rm -rf x/bad planner.sh",
                                      "printf '; made up\\n(drop ball1 b)\\n' > \"$3\"");
  auto p = makePlanner("external", "{planner: '" + planner.string() + "'}");
  const TaskPlanResult r = p->plan(tiny(), Deadline::in(10));
  EXPECT_EQ(r.status, TaskPlanStatus::Error);
  EXPECT_NE(r.message.find("step 0 (drop ball1 b): precondition (carry ball1) does not hold"),
            std::string::npos)
      << r.message;
}

TEST(ExternalPlugin, ReadsPlansFromStdout) {
  const ScratchDir dir;
  const fs::path planner =
      dir.script("stdout.sh",
                 "echo 'planning...'\necho '0.000: (pick ball1 a) [1]'\n"
                 "echo '1.000: (move a b) [1]'\necho '2.000: (drop ball1 b) [1]'");
  auto p = makePlanner(
      "external", "{command: '{planner} {domain} {problem}', planner: '" + planner.string() + "'}");
  const TaskPlanResult r = p->plan(tiny(), Deadline::in(10));
  ASSERT_TRUE(r.solved()) << r.message;
  EXPECT_EQ(r.plan.size(), 3u);
}

TEST(ExternalPlugin, KillsThePlannerAtTheDeadline) {
  const ScratchDir dir;
  const fs::path planner = dir.script("slow.sh", "sleep 30");
  auto p = makePlanner("external", "{planner: '" + planner.string() + "', time_limit: 0.3}");
  const auto start = std::chrono::steady_clock::now();
  const TaskPlanResult r = p->plan(tiny(), Deadline::never());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.status, TaskPlanStatus::Timeout) << r.message;
  EXPECT_LT(seconds, 20.0);  // not the 30 s of the script (a loose bound, not a timing test)
}

TEST(ExternalPlugin, ValidatesItsSettings) {
  EXPECT_THROW(makePlanner("external", "{command: '{planner} {domain}'}"),
               ConfigError);  // no planner
  EXPECT_THROW(makePlanner("external", "{command: '{solver} {domain}', planner: x}"), ConfigError);
  EXPECT_THROW(makePlanner("external", "{command: \"'{planner}\", planner: x}"), ConfigError);
  EXPECT_THROW(makePlanner("external", "{planner: x, colour: red}"), ConfigError);
  EXPECT_THROW(makePlanner("external", "{command: 'p {domain} {problem}', plan_from: file}"),
               ConfigError);
  const auto missing = makePlanner("external", "{planner: /nonexistent/planner}");
  const TaskPlanResult r = missing->plan(tiny(), Deadline::in(5));
  EXPECT_EQ(r.status, TaskPlanStatus::Error);
}

}  // namespace
}  // namespace refinery

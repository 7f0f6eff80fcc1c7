// The `external` task planner: writes the task as PDDL files, runs a planner executable on
// them, reads its plan (a plan file or stdout, IPC format) and validates it with the core
// validator before returning it.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "child_process.h"
#include "command_template.h"
#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"
#include "refinery/sdk/register.h"

namespace refinery::external {
namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw PluginError("external planner: cannot write " + path.string());
}

/// The last non-empty line of a text (what a failing planner said last).
std::string lastLine(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  std::string last;
  while (std::getline(lines, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  return last;
}

/// Only the lines of a planner's stdout that are plan steps ("(...)" or "t: (...)").
std::string planLines(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  std::string out;
  while (std::getline(lines, line)) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const std::size_t open = line.find('(');
    if (open == std::string::npos) continue;
    const std::string before = line.substr(first, open - first);
    if (before.find_first_not_of("0123456789.: \t") != std::string::npos) continue;
    out += line + "\n";
  }
  return out;
}

/// A temporary folder that is removed again (unless kept for debugging).
class TempDir {
 public:
  explicit TempDir(bool keep) : keep_(keep) {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "refinery-plan-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw PluginError("external planner: cannot create a temporary folder in " +
                        std::filesystem::temp_directory_path().string());
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!keep_) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool keep_;
};

struct ExternalSettings {
  std::vector<std::string> words;  ///< the command template split into argv
  std::string planner;             ///< {planner}
  bool plan_from_stdout = false;
  double time_limit = 0.0;
  std::vector<int> unsolvable_exit_codes;
  bool keep_files = false;
};

class ExternalPlanner final : public TaskPlanner {
 public:
  explicit ExternalPlanner(ExternalSettings settings) : settings_(std::move(settings)) {}

  TaskPlanResult plan(const pddl::Task& task, Deadline deadline) override {
    const auto start = std::chrono::steady_clock::now();
    TaskPlanResult result = run(task, deadline.capped(settings_.time_limit));
    result.stats.time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

 private:
  TaskPlanResult run(const pddl::Task& task, Deadline deadline) const {
    TaskPlanResult result;
    const TempDir dir(settings_.keep_files);
    const auto domain = dir.path() / "domain.pddl";
    const auto problem = dir.path() / "problem.pddl";
    const auto plan_file = dir.path() / "plan.txt";
    const auto out_file = dir.path() / "stdout.txt";
    const auto err_file = dir.path() / "stderr.txt";
    writeText(domain, task.domainText());
    writeText(problem, task.problemText());
    const std::vector<std::string> argv =
        substitute(settings_.words, {{"planner", settings_.planner},
                                     {"domain", domain.string()},
                                     {"problem", problem.string()},
                                     {"plan", plan_file.string()}});
    const ChildOutcome child = runChild(argv, dir.path(), out_file, err_file, deadline);
    const std::string who = "external planner '" + argv.front() + "'";
    if (!child.started) {
      result.status = TaskPlanStatus::Error;
      result.message = who + " could not be started: " + child.start_error;
      return result;
    }
    if (child.timed_out) {
      result.status = TaskPlanStatus::Timeout;
      result.message = who + " was stopped at the deadline";
      return result;
    }
    const std::string said = lastLine(readText(err_file));
    if (child.signal != 0) {
      result.status = TaskPlanStatus::Error;
      result.message = who + " was killed by signal " + std::to_string(child.signal) +
                       (said.empty() ? "" : ": " + said);
      return result;
    }
    std::string plan_text;
    std::string source;
    if (settings_.plan_from_stdout) {
      plan_text = planLines(readText(out_file));
      source = "stdout of " + argv.front();
    } else if (std::filesystem::exists(plan_file)) {
      plan_text = readText(plan_file);
      source = plan_file.string();
    }
    const bool no_plan = plan_text.find('(') == std::string::npos;
    if (no_plan && !(child.exit_code == 0 && settings_.plan_from_stdout && planIsEmptyOk(task))) {
      const bool unsolvable =
          std::find(settings_.unsolvable_exit_codes.begin(), settings_.unsolvable_exit_codes.end(),
                    child.exit_code) != settings_.unsolvable_exit_codes.end();
      result.status = unsolvable ? TaskPlanStatus::Unsolvable : TaskPlanStatus::Error;
      result.message = who + " exited with code " + std::to_string(child.exit_code) +
                       " and gave no plan" + (said.empty() ? "" : ": " + said);
      return result;
    }
    try {
      result.plan = pddl::parsePlan(plan_text, source);
    } catch (const PddlError& e) {
      result.status = TaskPlanStatus::Error;
      result.message = who + " wrote an unreadable plan: " + e.what();
      return result;
    }
    const pddl::PlanValidation check = pddl::validatePlan(task, result.plan);
    if (!check.valid) {
      result.status = TaskPlanStatus::Error;
      result.message = who + " returned an invalid plan: " + check.message;
      return result;
    }
    result.status = TaskPlanStatus::Solved;
    result.cost = check.cost;
    return result;
  }

  /// An empty plan from stdout is a real answer only when the goal holds initially.
  static bool planIsEmptyOk(const pddl::Task& task) { return pddl::validatePlan(task, {}).valid; }

  ExternalSettings settings_;
};

/// Settings:
///   command: the command line, default "{planner} {domain} {problem} {plan}". Split into
///            words first ('...' or "..." group), then {planner} {domain} {problem} {plan}
///            are replaced inside words, so paths never become extra words or shell syntax.
///   planner: the executable for {planner} (relative paths resolve against the config's
///            folder; a bare name is searched in PATH). Required when the command uses it.
///   plan_from: file|stdout   where the plan is read (default: file when the command has
///            {plan}, else stdout)
///   time_limit: seconds per plan() call on top of the caller's deadline (default 0 = none)
///   unsolvable_exit_codes: exit codes that mean "no plan exists" when no plan is written
///            (default [1], the refinery CLI's)
///   keep_files: true|false keep the temporary folder with the PDDL and plan files
class ExternalPlannerFactory final : public TaskPlannerFactory {
 public:
  std::string description() const override {
    return "runs an external PDDL planner executable and validates its plan";
  }
  std::unique_ptr<TaskPlanner> create(const std::string& /*name*/, const YAML::Node& config,
                                      const PluginContext& context) const override {
    ConfigReader reader(config, context.config_file, context.key_path);
    reader.allow("plugin");
    ExternalSettings settings;
    const std::string command =
        reader.get<std::string>("command", "{planner} {domain} {problem} {plan}");
    std::set<std::string> used;
    try {
      settings.words = splitTemplate(command);
      used = placeholders(settings.words);
    } catch (const std::invalid_argument& e) {
      reader.failAt("command", e.what());
    }
    for (const auto& name : used)
      if (name != "planner" && name != "domain" && name != "problem" && name != "plan")
        reader.failAt("command", "unknown placeholder {" + name +
                                     "} (valid: {planner} {domain} {problem} {plan})");
    if (used.count("planner") != 0) {
      const std::string planner = reader.require<std::string>("planner");
      settings.planner = planner.find('/') == std::string::npos
                             ? planner
                             : reader.getPath("planner", context.config_dir, true).string();
    } else {
      reader.allow("planner");
    }
    const std::string from = reader.getChoice(
        "plan_from", used.count("plan") != 0 ? "file" : "stdout", {"file", "stdout"});
    settings.plan_from_stdout = from == "stdout";
    if (!settings.plan_from_stdout && used.count("plan") == 0)
      reader.failAt("plan_from", "plan_from: file needs {plan} in the command");
    settings.time_limit = reader.getPositive("time_limit", 0.0, true);
    if (reader.has("unsolvable_exit_codes")) {
      for (const auto& code : reader.child("unsolvable_exit_codes")) {
        try {
          settings.unsolvable_exit_codes.push_back(code.as<int>());
        } catch (const YAML::Exception&) {
          reader.failAt("unsolvable_exit_codes", "expected a list of integers");
        }
      }
    } else {
      settings.unsolvable_exit_codes = {1};
    }
    settings.keep_files = reader.get<bool>("keep_files", false);
    reader.finish();
    return std::make_unique<ExternalPlanner>(std::move(settings));
  }
};

}  // namespace
}  // namespace refinery::external

using refinery::external::ExternalPlannerFactory;
REFINERY_REGISTER_TASK_PLANNER(ExternalPlannerFactory, "external")

#include "motion/motion_bench.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "refinery/error.h"

namespace refinery::app {

namespace fs = std::filesystem;

namespace {

/// "scene0001.yaml" -> ("scene", "0001"); false for any other name. (By hand: GCC 12's
/// std::regex trips -Wmaybe-uninitialized in the sanitizer build.)
bool splitProblemFile(const std::string& name, std::string& kind, std::string& number) {
  static const std::string kSuffix = ".yaml";
  for (const char* prefix : {"scene", "request"}) {
    const std::string p(prefix);
    if (name.size() <= p.size() + kSuffix.size() || name.compare(0, p.size(), p) != 0 ||
        name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
      continue;
    const std::string digits = name.substr(p.size(), name.size() - p.size() - kSuffix.size());
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c)) != 0;
        }))
      continue;
    kind = p;
    number = digits;
    return true;
  }
  return false;
}

/// The pairs of one folder, by number.
std::vector<MotionBenchProblem> pairsIn(const fs::path& dir) {
  std::map<std::string, std::pair<fs::path, fs::path>> by_number;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::string kind, number;
    if (!entry.is_regular_file() ||
        !splitProblemFile(entry.path().filename().string(), kind, number))
      continue;
    auto& pair = by_number[number];
    (kind == "scene" ? pair.first : pair.second) = entry.path();
  }
  std::vector<MotionBenchProblem> out;
  const std::string family = dir.filename().string();
  for (const auto& [number, pair] : by_number) {
    if (pair.first.empty() || pair.second.empty()) {
      throw ConfigError(
          (dir / ((pair.first.empty() ? "request" : "scene") + number + ".yaml")).string() +
          ": has no " + (pair.first.empty() ? "scene" : "request") + number + ".yaml beside it");
    }
    out.push_back({family, family + "/" + number, pair.first, pair.second});
  }
  return out;
}

double percentile(std::vector<double> sorted, double q) {
  // Linear interpolation between the closest ranks (numpy's default).
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - static_cast<double>(lo));
}

MotionBenchSummary summarize(const std::string& family,
                             const std::vector<const MotionBenchRow*>& rows) {
  MotionBenchSummary s;
  s.family = family;
  std::vector<double> times;
  for (const MotionBenchRow* r : rows) {
    ++s.problems;
    if (r->status == "bad_input") ++s.bad_input;
    if (r->validated && !*r->validated) ++s.invalid;
    if (!r->solved) continue;
    ++s.solved;
    times.push_back(r->time_s);
  }
  if (times.empty()) return s;
  std::sort(times.begin(), times.end());
  s.median_s = percentile(times, 0.5);
  s.p95_s = percentile(times, 0.95);
  s.max_s = times.back();
  double sum = 0.0;
  for (double t : times) sum += t;
  s.mean_s = sum / static_cast<double>(times.size());
  return s;
}

std::string ms(const std::optional<double>& seconds) {
  if (!seconds) return "–";
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(*seconds < 0.01 ? 3 : 1);
  text << *seconds * 1000.0;
  return text.str();
}

/// One problem planned as `query` says, its scene and request the problem's. Bad input in
/// its files is the row's status.
MotionBenchRow runProblem(const MotionBenchProblem& problem, MotionQuery query,
                          const std::shared_ptr<const RobotModel>& robot, PluginLoader& loader) {
  MotionBenchRow row;
  row.problem = problem.id;
  row.family = problem.family;
  query.scene = problem.scene;
  query.request = problem.request;
  try {
    const ResolvedQuery resolved = resolveQuery(query, robot);
    const MotionAnswer answer = planQuery(query, resolved, loader);
    const MotionPlanResult& r = answer.result;
    row.status = toString(r.status);
    row.time_s = r.planning_time_s;
    row.simplified_time_s = r.simplify_time_s;
    row.path_length = answer.path_length;
    row.states_checked = r.states_checked;
    row.message = r.message;
    if (answer.validation) {
      row.validated = answer.validation->valid;
      if (!answer.validation->valid) row.message = answer.validation->detail;
    }
    row.solved = r.solved() && row.validated.value_or(true);
  } catch (const ConfigError& e) {
    row.status = "bad_input";
    row.message = e.what();
  } catch (const ModelError& e) {
    row.status = "bad_input";
    row.message = e.what();
  }
  return row;
}

}  // namespace

std::vector<MotionBenchProblem> findMotionProblems(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ConfigError(dir.string() + ": not a folder of problems");
  std::vector<MotionBenchProblem> out = pairsIn(dir);
  std::vector<fs::path> folders;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_directory()) folders.push_back(entry.path());
  std::sort(folders.begin(), folders.end());
  for (const fs::path& folder : folders) {
    auto more = pairsIn(folder);
    out.insert(out.end(), more.begin(), more.end());
  }
  if (out.empty()) {
    throw ConfigError(dir.string() +
                      ": no problems (sceneNNNN.yaml and requestNNNN.yaml pairs) in it or in "
                      "its folders");
  }
  return out;
}

std::vector<MotionBenchRow> runMotionBench(const std::vector<MotionBenchProblem>& problems,
                                           const MotionBenchOptions& options) {
  RobotLoadOptions load;
  load.srdf = options.query.srdf;
  const std::shared_ptr<const RobotModel> robot = RobotModel::load(options.query.robot, load);
  std::vector<MotionBenchRow> rows(problems.size());
  std::mutex mutex;
  std::size_t next = 0;
  int done = 0;
  // What no single problem causes (a plugin that is not there, a bad setting) ends the
  // bench: the first such error stops every worker and is thrown from here.
  std::exception_ptr failure;
  auto plan_until_done = [&] {
    PluginLoader::Options loader_options;
    loader_options.paths = options.plugin_paths;
    PluginLoader loader(loader_options);
    for (;;) {
      std::size_t i = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next == problems.size()) return;
        i = next++;
      }
      MotionBenchRow row = runProblem(problems[i], options.query, robot, loader);
      std::lock_guard<std::mutex> lock(mutex);
      rows[i] = std::move(row);
      ++done;
      if (options.on_row) options.on_row(rows[i], done, static_cast<int>(problems.size()));
    }
  };
  auto work = [&] {
    try {
      plan_until_done();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      next = problems.size();
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < std::max(1, options.jobs); ++j) workers.emplace_back(work);
  for (std::thread& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
  return rows;
}

std::vector<MotionBenchSummary> summarizeMotionBench(const std::vector<MotionBenchRow>& rows) {
  std::vector<std::string> families;
  std::map<std::string, std::vector<const MotionBenchRow*>> by_family;
  std::vector<const MotionBenchRow*> all;
  for (const MotionBenchRow& r : rows) {
    if (by_family.count(r.family) == 0) families.push_back(r.family);
    by_family[r.family].push_back(&r);
    all.push_back(&r);
  }
  std::vector<MotionBenchSummary> out;
  for (const auto& f : families) out.push_back(summarize(f, by_family[f]));
  out.push_back(summarize("all", all));
  return out;
}

std::string motionBenchCsv(const std::vector<MotionBenchRow>& rows) {
  std::ostringstream csv;
  csv.precision(9);
  csv << "problem,family,status,solved,time_s,simplified_time_s,path_length,states_checked,"
         "validated\n";
  for (const MotionBenchRow& r : rows) {
    csv << r.problem << "," << r.family << "," << r.status << "," << (r.solved ? 1 : 0) << ","
        << r.time_s << "," << r.simplified_time_s << "," << r.path_length << "," << r.states_checked
        << "," << (r.validated ? (*r.validated ? "1" : "0") : "") << "\n";
  }
  return csv.str();
}

std::string motionSummaryJson(const std::vector<MotionBenchSummary>& summaries,
                              const std::string& about) {
  nlohmann::json j = {{"about", about}, {"families", nlohmann::json::array()}};
  auto opt = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json();
  };
  for (const MotionBenchSummary& s : summaries) {
    j["families"].push_back({{"family", s.family},
                             {"problems", s.problems},
                             {"solved", s.solved},
                             {"invalid", s.invalid},
                             {"bad_input", s.bad_input},
                             {"median_s", opt(s.median_s)},
                             {"mean_s", opt(s.mean_s)},
                             {"p95_s", opt(s.p95_s)},
                             {"max_s", opt(s.max_s)}});
  }
  return j.dump(2) + "\n";
}

std::string motionSummaryMarkdown(const std::vector<MotionBenchSummary>& summaries,
                                  const std::string& about) {
  std::ostringstream md;
  md << "# Motion bench\n\n"
     << about << "\n\n"
     << "| family | solved | median (ms) | mean (ms) | p95 (ms) | max (ms) | invalid | bad input "
        "|\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const MotionBenchSummary& s : summaries) {
    md << "| " << s.family << " | " << s.solved << "/" << s.problems << " | " << ms(s.median_s)
       << " | " << ms(s.mean_s) << " | " << ms(s.p95_s) << " | " << ms(s.max_s) << " | "
       << s.invalid << " | " << s.bad_input << " |\n";
  }
  md << "\n(Times are planning times, simplification included, over the solved problems; "
        "invalid: solutions the second collision plugin found in collision, counted as "
        "unsolved.)\n";
  return md.str();
}

}  // namespace refinery::app

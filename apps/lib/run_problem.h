#pragma once
// One problem of a run config, run as `refinery run` runs it: the pipeline, the problem of
// the seed, the TAMP loop, the optional re-validation in a second collision plugin, the run
// JSON and the pictures. The CLI's `run` and Python's refinery.run are this one function;
// they differ only in what they do with the result (print and write files, or return it).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "failure_tally.h"
#include "pictures/replay/sample_recorder.h"
#include "refinery/deadline.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config.h"
#include "run_output.h"

namespace refinery::app {

struct RunRequest {
  std::optional<std::uint64_t> seed;  ///< the config's seed when empty
  /// Re-check every final trajectory densely in a world of this collision plugin ("": no).
  std::string validate_with;
  /// Keep every rejected sample, for the replay (replayHtml); observing changes no draw.
  bool record_samples = false;
  /// Sees every event of every refinement too (Python: its Ctrl-C cancel points).
  RefinementObserver* observer = nullptr;
  /// The config as the user named it: the pictures' subtitle shows it.
  std::string config_label;
};

/// The run, kept with its pipeline and problem so that the pictures can be drawn from it.
class ProblemRun {
 public:
  /// Runs the problem; `deadline` bounds the whole of it, loading included.
  ProblemRun(const RunConfig& config, PluginLoader& loader, const RunRequest& request,
             const Deadline& deadline);
  ProblemRun(const ProblemRun&) = delete;
  ProblemRun& operator=(const ProblemRun&) = delete;
  ~ProblemRun();

  const RunOutcome& outcome() const { return outcome_; }
  std::uint64_t seed() const { return seed_; }
  /// What `refinery run --json` writes (runJson, with the validation's fields when asked).
  const nlohmann::json& json() const { return json_; }
  /// Every failed step of every refinement, counted (also the JSON's `failures`).
  const FailureTally& failures() const { return failures_; }
  /// Set when the request named a plugin to validate with.
  const std::optional<RunValidation>& validation() const { return validation_; }

  /// The browser replay (one self-contained HTML page).
  std::string replayHtml();
  /// The run's top-view SVG.
  std::string svg();

 private:
  std::string subtitle() const;

  class Observers;
  RunRequest request_;
  Pipeline pipeline_;
  std::uint64_t seed_ = 0;
  std::unique_ptr<DomainProblem> problem_;
  SampleRecorder recorder_;
  FailureTally failures_;
  RunOutcome outcome_;
  std::optional<RunValidation> validation_;
  nlohmann::json json_;
};

}  // namespace refinery::app

#pragma once
// Ctrl-C during a long call of the Python module. The call runs with the GIL released, so
// Python's own SIGINT handling cannot act until it returns. While the call runs, a
// SigintGuard puts in a handler that only sets a flag (as `refinery bench` does); the call
// looks at the flag at its cancel points and stops there by throwing Interrupted, which
// the module turns into KeyboardInterrupt. Cancel points: every sample and every
// motion-planning outcome of a run (refinery.run), the end of every training problem
// (refinery.train), and between the runs of a bench (refinery.bench: no new run starts,
// like the CLI). A second Ctrl-C gets the handler that was there before (Python's).

#include <atomic>

#include "refinery/refinement/refinement_problem.h"

namespace refinery::python {

/// Thrown at a cancel point after Ctrl-C. Not a std::exception, so that no code that
/// turns exceptions into Refinery errors on the way (a plugin boundary) wraps it.
struct Interrupted {};

/// Installs the flag-setting SIGINT handler for its lifetime, when called from the main
/// thread and SIGINT is not ignored; otherwise does nothing.
class SigintGuard {
 public:
  SigintGuard();
  ~SigintGuard();
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

  /// Whether Ctrl-C came since the guard was made.
  static bool interrupted();
  /// Throws Interrupted when interrupted().
  static void check();
  /// The flag itself (BenchRunOptions::stop).
  static const std::atomic<bool>* flag();

 private:
  bool installed_ = false;
  void (*previous_)(int) = nullptr;
};

/// A RefinementObserver that is cancel points, passing each event on to `next` (if any),
/// e.g. the SampleRecorder of the HTML replay.
class InterruptObserver final : public RefinementObserver {
 public:
  explicit InterruptObserver(RefinementObserver* next = nullptr) : next_(next) {}
  void onStart(const RefinementProblem& problem) override {
    SigintGuard::check();
    if (next_) next_->onStart(problem);
  }
  void onSample(int param, bool ik_feasible) override {
    SigintGuard::check();
    if (next_) next_->onSample(param, ik_feasible);
  }
  void onMotion(std::size_t op, const StepOutcome& outcome) override {
    SigintGuard::check();
    if (next_) next_->onMotion(op, outcome);
  }
  void onStep(std::size_t op, const StepOutcome& outcome) override {
    if (next_) next_->onStep(op, outcome);
  }
  void onResample(int param) override {
    SigintGuard::check();
    if (next_) next_->onResample(param);
  }

 private:
  RefinementObserver* next_;
};

}  // namespace refinery::python

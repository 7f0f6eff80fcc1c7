#include "interrupt.h"

#include <csignal>

#include <pybind11/pybind11.h>

namespace refinery::python {

namespace {

// A signal handler can only reach a flag with static storage.
std::atomic<bool> sigint_seen{false};
// The handler the first Ctrl-C restores, so that a second one acts at once.
std::atomic<void (*)(int)> restore_on_first{nullptr};

extern "C" void onSigint(int) {
  sigint_seen.store(true);
  if (auto* previous = restore_on_first.load()) std::signal(SIGINT, previous);
}

bool onMainThread() {
  // Python delivers signals to its main thread only; the GIL is held here.
  return PyThread_get_thread_ident() == pybind11::module_::import("threading")
                                            .attr("main_thread")()
                                            .attr("ident")
                                            .cast<unsigned long>();
}

}  // namespace

SigintGuard::SigintGuard() {
  sigint_seen.store(false);
  if (!onMainThread()) return;
  void (*previous)(int) = std::signal(SIGINT, onSigint);
  if (previous == SIG_IGN || previous == SIG_ERR) {
    if (previous == SIG_IGN) std::signal(SIGINT, SIG_IGN);
    return;
  }
  previous_ = previous;
  restore_on_first.store(previous);
  installed_ = true;
}

SigintGuard::~SigintGuard() {
  if (!installed_) return;
  std::signal(SIGINT, previous_);
  restore_on_first.store(nullptr);
}

bool SigintGuard::interrupted() {
  return sigint_seen.load();
}

void SigintGuard::check() {
  if (sigint_seen.load()) throw Interrupted{};
}

const std::atomic<bool>* SigintGuard::flag() {
  return &sigint_seen;
}

}  // namespace refinery::python

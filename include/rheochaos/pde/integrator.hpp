#pragma once
// pde::integrate: pde::run (run.hpp) for callers that want a failure as an exception. New code
// should call pde::run and look at RunOutcome::status.
#include <stdexcept>
#include <string>
#include <utility>

#include "rheochaos/pde/run.hpp"

namespace rheochaos::pde {

// A failed integration (RunStatus::failed): the time and the last good state.
class IntegrationError : public std::runtime_error {
 public:
  IntegrationError(const std::string& what, double t, State last_good)
      : std::runtime_error(what), t_(t), last_good_(std::move(last_good)) {}
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] const State& last_good_state() const { return last_good_; }

 private:
  double t_;
  State last_good_;
};

// FailureKind::negative_stress.
class NegativeStressError : public IntegrationError {
 public:
  using IntegrationError::IntegrationError;
};

// pde::run, but a failed outcome throws NegativeStressError (FailureKind::negative_stress) or
// IntegrationError (solver, diverged) with RunOutcome::reason, t_reached and final_state.
RunOutcome integrate(const Run& run, const Observers& observers = {}, const std::atomic<bool>* stop = nullptr);

}  // namespace rheochaos::pde

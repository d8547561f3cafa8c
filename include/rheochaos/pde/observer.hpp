#pragma once
// Observers of PDE runs (run.hpp): what a run reports while it goes. File writers
// (recording/pde_recorder.hpp), progress bars and stop conditions are observers; a run calls
// them in the order given. References are valid during the call only: copy what you keep.
// Exceptions thrown by observers propagate unchanged.
#include <string>
#include <vector>

#include "rheochaos/pde/run_statistics.hpp"

namespace rheochaos::pde {

class SemiDiscreteSystem;
struct Run;
struct RunOutcome;

struct SolverStats {
  long steps = 0;
  long rhs_evals = 0;  // CVODE: f evaluations; IDA: residual evaluations
  long jac_evals = 0;
  long nonlinear_iterations = 0;
  long nonlinear_failures = 0;
  long error_test_failures = 0;
  int last_order = 0;
  double last_step = 0.0;
};

// One output time.
struct Snapshot {
  double t = 0.0;
  const std::vector<double>& y;      // grid nodes
  const std::vector<double>& sigma;  // σ at every node
  const std::vector<double>& w;
  const std::vector<double>& gdot;
  double mean_gdot = 0.0;       // (1/L) ∫γ̇ dy
  double wall_velocity = 0.0;   // ∫γ̇ dy: velocity of the top relative to the bottom
  double plate_velocity = 0.0;  // the plate unknown V (plate), else = wall_velocity
  double min_sigma = 0.0, max_sigma = 0.0, min_gdot = 0.0, max_gdot = 0.0;
  SolverStats stats;                     // cumulative since the (re)start
  const std::vector<double>& unknowns;   // raw state (checkpoint with t)
};

struct RunInfo {
  const SemiDiscreteSystem& system;
  const Run& run;
  std::string description;  // state_description(run)
  double t0 = 0.0;          // where this call starts: t_start, or the resume time
  bool resumed = false;     // continues Run::resume (its state is not reported again)
};

class Observer {
 public:
  virtual ~Observer() = default;
  // Once, before the first output.
  virtual void on_start(const RunInfo& /*info*/) {}
  // Every output time: the initial state first (not on resume), then each time of the schedule.
  virtual void on_output(const Snapshot& snapshot) = 0;
  // Once, with the outcome (completed, stopped or failed).
  virtual void on_finish(const RunOutcome& /*outcome*/) {}
};

using Observers = std::vector<Observer*>;
using IntegrationObserver = Observer;  // the name before 0.3

}  // namespace rheochaos::pde

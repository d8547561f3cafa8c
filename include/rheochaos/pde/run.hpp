#pragma once
// A run of the σ–w model as a library call: the problem (physics), the grid, the solver and the
// output schedule, each validating itself, advanced by SUNDIALS (CVODE: variable-order BDF,
// Newton, analytic Jacobian; band, dense or GMRES linear solver; or IDA on the residual form).
// No I/O, no global state: any number of runs in parallel threads, each with its own Run.
//
// Usage:
//   pde::Run run;                          // φ = 0.7975, walls, σ₀ = 0.17, L = 10, fd2, CVODE
//   run.output.t_end = 300;
//   MyObserver obs;                        // derives from pde::Observer (observer.hpp)
//   pde::RunOutcome outcome = pde::run(run, {&obs}, &stop_flag);
//   switch (outcome.status) { completed, stopped (stop_flag set), failed (outcome.reason) }
//
// Resume: set Run::resume to {outcome.final_state, outcome.samples} (or a checkpointed state
// and the stored series): the solver is re-initialised there (BDF restarts at order 1), on the
// same output grid as the uninterrupted run, so resumed output agrees with it to the
// integration tolerance and the statistics are those of the whole run. output.t_end may be
// larger than the earlier call's: that extends the run. state_description(run) is a text of
// every setting that changes the trajectory: store it with a checkpoint and compare on resume.
//
// Errors: std::invalid_argument for bad settings (messages name the value), a flowing initial
// condition where no flow exists (γ̇(σ₀) ≤ 0), a bad profile or resume state (wrong size, not
// finite, outside [t_start, t_end)). A failing integration is an outcome, not an exception.
// Exceptions thrown by observers propagate unchanged.
#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rheochaos/pde/grid_settings.hpp"
#include "rheochaos/pde/observer.hpp"
#include "rheochaos/pde/output_schedule.hpp"
#include "rheochaos/pde/problem.hpp"
#include "rheochaos/pde/run_statistics.hpp"
#include "rheochaos/pde/semi_discrete_system.hpp"
#include "rheochaos/pde/solver_settings.hpp"

namespace rheochaos::pde {

// A complete state: time and the raw unknown vector (SemiDiscreteSystem layout).
struct State {
  double t = 0.0;
  std::vector<double> unknowns;
};

// Where a resumed run continues, and what it reported before (for its statistics).
struct Resume {
  State state;
  std::vector<OutputSample> earlier;  // the output series up to state.t (may be empty)
};

struct Run {
  Problem problem;
  GridSettings grid;
  SolverSettings solver;
  OutputSchedule output;
  std::optional<Resume> resume;

  // Each part's validate(), then what needs two of them: the grid for the boundary condition
  // (too coarse for the scheme), the linear solver for the scheme and size, σ₀(t) over the
  // schedule's window, and the resume time in [t_start, t_end).
  void validate() const;
};

enum class RunStatus {
  completed,  // reached output.t_end
  stopped,    // the stop flag was set: ended cleanly at an output time before t_end
  failed,     // see RunOutcome::failure and reason
};
[[nodiscard]] std::string_view to_string(RunStatus);  // "completed" | "stopped" | "failed"

enum class FailureKind {
  none,
  solver,           // CVODE/IDA gave up (step size too small, too many steps, convergence)
  diverged,         // |σ|, |w| or |γ̇| exceeded SolverSettings::divergence_limit, or not finite
  negative_stress,  // NegativeStress::reject and σ reached 0 somewhere (located by root finding)
};
[[nodiscard]] std::string_view to_string(FailureKind);

struct RunOutcome {
  RunStatus status = RunStatus::completed;
  FailureKind failure = FailureKind::none;
  std::string reason;     // failed: one line saying what, where and when
  double t_reached = 0.0;  // completed: t_end; stopped: the last output; failed: the failure time
  // completed, stopped: the state at t_reached (checkpoint it to resume or extend the run);
  // failed: the last good (finite) state, at final_state.t ≤ t_reached (negative stress: the
  // state at the crossing).
  State final_state;
  SolverStats stats;                 // of this call (since the (re)start)
  std::vector<OutputSample> samples;  // the whole output series (Resume::earlier, then this call's)
  RunStatistics statistics;          // run_statistics(samples, run.output)

  [[nodiscard]] bool completed() const { return status == RunStatus::completed; }
};

// The semi-discrete system for these settings (validates them).
[[nodiscard]] SemiDiscreteSystem make_system(const Run& run);
// The initial unknowns (before resume).
[[nodiscard]] std::vector<double> initial_state(const Run& run, const SemiDiscreteSystem& system);
// Everything that fixes the trajectory, as one line ("phi=…, b=…, …, scheme=fd2, …").
[[nodiscard]] std::string state_description(const Run& run);

// Runs the integration. `stop` (may be null) is polled after every output time; once it is
// true the run ends at that output (RunStatus::stopped). Choose the output interval to bound
// the reaction time to SIGINT.
[[nodiscard]] RunOutcome run(const Run& run, const Observers& observers = {},
                             const std::atomic<bool>* stop = nullptr);

}  // namespace rheochaos::pde

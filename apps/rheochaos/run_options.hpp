#pragma once
// The flags that define one model run — physics, initial state, grid, solver — bound straight
// to a pde::Run, with one set of names and defaults for every command that integrates the
// model (integrate, lyapunov, classify, sweep). Names are parsed by the library in build().
#include <CLI/CLI.hpp>

#include <string>

#include "model_options.hpp"
#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/pde/run.hpp"

namespace rheochaos::cli {

struct RunOptions {
  ModelOptions model;
  pde::Run run;  // numbers go straight in; the names' defaults are the library's
  std::string scheme{pde::to_string(run.grid.scheme)};
  std::string bc{model::to_string(run.problem.bc)};
  std::string integrator{pde::to_string(run.solver.integrator)};
  std::string linear_solver{pde::to_string(run.solver.linear_solver)};
  std::string initial = "flow";  // flow | jammed | FILE (a profile: fields.h5 or a table)
  std::string perturbation{pde::to_string(run.problem.initial.perturbation.kind)};

  // Validated run (a profile FILE is read here); throws std::invalid_argument naming the flag.
  [[nodiscard]] pde::Run build() const;
};

// The "Run" and "Numerics" groups (not --t-end and the output schedule: the caller's).
void add_run_options(CLI::App& app, RunOptions& options);

// --transient, --t-max, --t-min, --tolerance, --absolute-tolerance, --qr-interval, --blocks.
void add_lyapunov_options(CLI::App& app, analysis::LyapunovSettings& settings);

// --progress auto|always|never into `mode`, in `group`.
void add_progress_option(CLI::App& app, std::string& mode, const std::string& group);

// Every option of `app` takes the last of repeated values, so that a base command line can be
// refined by appending flags.
void take_last_values(CLI::App& app);

}  // namespace rheochaos::cli

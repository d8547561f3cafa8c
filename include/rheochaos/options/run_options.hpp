#pragma once
// The options that define one model run — physics, initial state, grid, solver — bound straight
// to a pde::Run, with one set of names and defaults for every command that integrates the model
// (integrate, lyapunov, classify, sweep); and the Lyapunov and progress options they share.
#include <string>

#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/options/model_options.hpp"
#include "rheochaos/pde/run.hpp"
#include "rheochaos/recording/pde_recorder.hpp"

namespace rheochaos::options {

struct RunRequest {
  ModelRequest model;
  pde::Run run;  // numbers go straight in; the names' defaults are the library's
  std::string scheme{pde::to_string(run.grid.scheme)};
  std::string bc{model::to_string(run.problem.bc)};
  std::string integrator{pde::to_string(run.solver.integrator)};
  std::string linear_solver{pde::to_string(run.solver.linear_solver)};
  std::string initial = "flow";  // flow | jammed | FILE (a profile: fields.h5 or a table)
  std::string perturbation{pde::to_string(run.problem.initial.perturbation.kind)};

  // Validated run (a profile FILE is read here); throws std::invalid_argument naming the option.
  [[nodiscard]] pde::Run build() const;
};

// The groups "Model", "Run" and "Numerics" (not --t-end and the output schedule: the caller's).
void add_run_options(OptionTable& table, RunRequest& request);

// --transient, --t-max, --t-min, --tolerance, --absolute-tolerance, --qr-interval, --blocks.
void add_lyapunov_options(OptionTable& table, analysis::LyapunovSettings& settings);

// integrate's files: --t-end (group "Run"), --output-interval, --field-every,
// --checkpoint-interval, --resume, --force (group "Output"; start mode set by start_mode()).
struct RecordingRequest {
  recording::PdeOutputSettings output;
  bool resume = false, force = false;
  // fresh, force or resume; throws std::invalid_argument naming the option for both, a resume
  // without a directory, or a checkpoint interval or field stride out of range.
  [[nodiscard]] io::StartMode start_mode() const;
};
void add_recording_options(OptionTable& table, pde::OutputSchedule& schedule, RecordingRequest& request);

// --progress auto | always | never (io::ProgressBar::parse_mode reads it).
void add_progress_option(OptionTable& table, std::string& mode);

}  // namespace rheochaos::options

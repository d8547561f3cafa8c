#pragma once
// The options of the commands that tell periodic from chaotic: lyapunov, classify, sweep (each
// with the run options of integrate).
#include <optional>
#include <string>

#include "rheochaos/analysis/run_classification.hpp"
#include "rheochaos/analysis/test_systems.hpp"
#include "rheochaos/options/run_options.hpp"
#include "rheochaos/sweep/axis.hpp"
#include "rheochaos/sweep/settings.hpp"
#include "rheochaos/sweep/sweep_run.hpp"

namespace rheochaos::options {

struct LyapunovRequest {
  RunRequest run;
  analysis::LyapunovSettings settings;
  std::string system = "model";  // model | lorenz | lorenz96
  int size = 40;
  double forcing = 8.0;
  std::string progress = "auto";
  // A validation system (system != "model"), with the run's tolerances in `settings`.
  [[nodiscard]] std::optional<analysis::ExampleSystem> test_system(analysis::LyapunovSettings& settings) const;
};
void add_lyapunov_command_options(OptionTable& table, LyapunovRequest& request);

struct ClassifyRequest {
  RunRequest run;
  analysis::RunClassificationSettings settings;
  std::string progress = "auto";
};
void add_classify_options(OptionTable& table, ClassifyRequest& request);

struct SweepRequest {
  RunRequest run;
  analysis::RunClassificationSettings classification;
  std::string x, y, progress = "auto";
  sweep::Output output;
  int seeds = 1, threads = 0;
  bool merge = false;
  // The grid and its runs (output.directory is the caller's); throws std::invalid_argument.
  [[nodiscard]] sweep::Settings build() const;
};
void add_sweep_options(OptionTable& table, SweepRequest& request);

}  // namespace rheochaos::options

#pragma once
// The flags that define one model run — physics, initial state, grid, tolerances — shared by
// the commands that integrate the model as a step of their own (lyapunov, classify), with
// `integrate`'s names and defaults.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "model_options.hpp"
#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/pde/run.hpp"

namespace rheochaos::cli {

struct RunOptions {
  ModelOptions model;
  double phi = 0.7975;
  double sigma = 0.17;
  std::string bc = "walls";
  double plate_mass = 1.0;
  double rate = std::nan("");
  double length = 10.0;
  int points = 200;
  std::string scheme = "fd2";
  double rtol = 1e-6;
  double atol = 1e-9;
  double max_step = 0.0;
  std::string initial = "flow";  // flow | jammed
  std::string perturbation = "random";
  double amplitude = 1e-3;
  int mode = 1;
  std::uint64_t seed = 1;

  // Validated settings (t_end and the output schedule are the caller's); throws
  // std::invalid_argument naming the flag.
  [[nodiscard]] pde::Run build() const;
};

void add_run_options(CLI::App& app, RunOptions& options);

// --transient, --t-max, --t-min, --tolerance, --absolute-tolerance, --qr-interval, --blocks.
void add_lyapunov_options(CLI::App& app, analysis::LyapunovSettings& settings);

}  // namespace rheochaos::cli

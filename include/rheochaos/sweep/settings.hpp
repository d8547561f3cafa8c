#pragma once
// What a sweep computes: a base run (every parameter not on an axis), the grid, how each run is
// classified, and the initial state of each point's run.
#include <atomic>
#include <string>

#include "rheochaos/analysis/run_classification.hpp"
#include "rheochaos/pde/run.hpp"
#include "rheochaos/sweep/grid.hpp"

namespace rheochaos::sweep {

enum class Start {
  flow_where_possible,  // stationary flow where γ̇(σ₀) > 0 (always under rate control), else jammed
  jammed,               // the jammed state everywhere
};

struct Settings {
  pde::Run base;  // its perturbation seed is the first initial condition's
  Grid grid;
  analysis::RunClassificationSettings classification;
  Start start = Start::flow_where_possible;

  // The grid's validate(), then every point's run: a value the model cannot take (φ outside the
  // a(φ) law's domain, σ₀, Γ or L not > 0, a grid too coarse for L, …) throws
  // std::invalid_argument naming the axis value, e.g. "sweep point phi = 1.2: phi = 1.2 is
  // outside the a(phi) law's domain [0, 1]". Also the classification settings.
  void validate() const;
  // The run of one task: the base with the axes' values, its start and seed.
  [[nodiscard]] pde::Run task_run(const Task& task) const;
  // Every setting that fixes the rows' values, as text, and its FNV-1a hash (16 hex digits):
  // the sweep file's fingerprint. The base run's values of swept parameters do not count.
  [[nodiscard]] std::string description() const;
  [[nodiscard]] std::string fingerprint() const;
};

}  // namespace rheochaos::sweep

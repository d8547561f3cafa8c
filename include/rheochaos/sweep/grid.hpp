#pragma once
// The tasks of a sweep: one per (grid point, initial condition). Points are numbered with x
// fastest, point = iy·nx + ix; task = point·seeds + seed. The task number is the row key of the
// sweep's file, so sorting by it gives the same file however the tasks were scheduled.
#include <cstddef>
#include <optional>
#include <string>

#include "rheochaos/sweep/axis.hpp"

namespace rheochaos::sweep {

struct Task {
  std::size_t index = 0, point = 0;
  int ix = 0, iy = 0, seed = 0;  // seed: 0 … seeds − 1, added to the run's perturbation seed
  double x = 0.0, y = 0.0;       // the axes' values (y unused without a second axis)
};

struct Grid {
  Axis x;
  std::optional<Axis> y;  // none: a one-dimensional sweep
  int seeds = 1;          // initial conditions per point (coexisting attractors), ≥ 1

  // Each axis' validate(), seeds ≥ 1, and two different parameters (std::invalid_argument
  // naming the axis given twice).
  void validate() const;
  [[nodiscard]] std::size_t points() const;
  [[nodiscard]] std::size_t tasks() const { return points() * static_cast<std::size_t>(seeds); }
  // std::out_of_range for index ≥ tasks().
  [[nodiscard]] Task task(std::size_t index) const;
  // "x=phi:0.79:0.82:32:lin y=sigma:0.001:1:32:log seeds=1"
  [[nodiscard]] std::string text() const;
};

}  // namespace rheochaos::sweep

#pragma once
// A sweep small enough for a unit test: 2 × 2 points of φ and σ₀ on a coarse, short run
// (11 nodes, L = 3, transient 5, averaging 10–20), about 0.1 s per point in Release.
#include "rheochaos/sweep/settings.hpp"

namespace rheochaos::testing {

inline sweep::Settings tiny_sweep(int seeds = 1) {
  sweep::Settings s;
  s.base.grid.scheme = pde::Scheme::fd2;
  s.base.grid.points = 11;
  s.base.grid.length = 3.0;
  s.grid.x = sweep::parse_axis("phi:0.79:0.8:2");
  s.grid.y = sweep::parse_axis("sigma:0.05:0.12:2:log");
  s.grid.seeds = seeds;
  s.classification.lyapunov.transient = 5;
  s.classification.lyapunov.min_time = 10;
  s.classification.lyapunov.max_time = 20;
  return s;
}

// The command-line flags of the same sweep.
inline const char* tiny_sweep_flags() {
  return "--x phi:0.79:0.8:2 --y sigma:0.05:0.12:2:log --scheme fd2 --points 11 --length 3 --transient 5 --t-min 10 --t-max 20";
}

}  // namespace rheochaos::testing

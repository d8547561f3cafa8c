#pragma once
// Shared set-up for the pde tests: the paper's paths and small helpers.
#include <cmath>
#include <vector>

#include "rheochaos/model/model_parameters.hpp"
#include "rheochaos/pde/integrator.hpp"

namespace pde_test {

using namespace rheochaos;

inline pde::Run base_run(double phi = 0.7975, double sigma0 = 0.17) {
  pde::Run run;
  run.problem.phi = phi;
  run.problem.drive = base::Drive::constant(sigma0);
  run.grid.length = 10;
  run.grid.points = 41;
  run.grid.scheme = pde::Scheme::fd2;  // pinned: the default grid was fd2 when these tests were written
  run.output.t_end = 1;
  run.problem.initial.perturbation.kind = pde::PerturbationKind::none;
  return run;
}

// Records every snapshot (copies).
struct Recorder : pde::IntegrationObserver {
  std::vector<double> t, mean_gdot, wall_velocity, plate_velocity, min_sigma;
  std::vector<std::vector<double>> sigma, w, gdot, unknowns;
  std::vector<pde::SolverStats> stats;
  void on_output(const pde::Snapshot& s) override {
    t.push_back(s.t);
    mean_gdot.push_back(s.mean_gdot);
    wall_velocity.push_back(s.wall_velocity);
    plate_velocity.push_back(s.plate_velocity);
    min_sigma.push_back(s.min_sigma);
    sigma.push_back(s.sigma);
    w.push_back(s.w);
    gdot.push_back(s.gdot);
    unknowns.push_back(s.unknowns);
    stats.push_back(s.stats);
  }
};

inline double max_abs_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

}  // namespace pde_test

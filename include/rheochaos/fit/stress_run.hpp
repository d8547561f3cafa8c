#pragma once
// The model's side of the Γ fit from run statistics: a stress-controlled run (constant σ₀ at
// the walls, the top or the plate) from stationary flow with the run's perturbation (its
// fixed seed: the same Γ gives the same series, bit for bit), sampled as the data are — every
// dt, `samples` values of the mean strain rate from t = transient on.
#include <cstddef>
#include <vector>

#include "rheochaos/pde/run.hpp"

namespace rheochaos::fit {

struct StressRunExperiment {
  // φ, a(φ), b, c, boundary condition, σ₀ (the drive), L, grid, solver and the initial
  // perturbation (kind, amplitude, seed). Γ and the output times are set by stress_run_rate.
  pde::Run run;
  double transient = 100.0;  // model time dropped before the first sample (> 0)

  // Throws std::invalid_argument naming the value: rate control, a transient that is not
  // finite or ≤ 0, a start that is not stationary flow, invalid run settings.
  void validate() const;
};

// Mean strain rate at transient + i·dt, i = 0 … samples − 1, for relaxation constant Gamma.
// Throws what pde::integrate throws (IntegrationError for a failed run).
[[nodiscard]] std::vector<double> stress_run_rate(const StressRunExperiment& experiment, double Gamma, double dt,
                                                  std::size_t samples);

}  // namespace rheochaos::fit

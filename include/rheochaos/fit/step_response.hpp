#pragma once
// The model's response to a stress step, the experiment the Γ fit compares with data: the
// system flows homogeneously and stationarily at σ₀ = sigma_before until t = 0, when the drive
// jumps to the drive's value (the walls' or the plate's stress, as the DEM's `dem stress --drive step`
// does to its top wall). After the step the stress diffuses in from the driven boundary
// (∂ₜγ̇ = ∂ᵧ²σ) while the microstructure relaxes at the rate γ̇/Γ — the full response, not only
// its relaxational asymptote — and the observable is the mean strain rate (1/L)∫γ̇ dy.
#include <vector>

#include "rheochaos/pde/integrator.hpp"

namespace rheochaos::fit {

struct StepExperiment {
  // The model and its discretisation: φ, a(φ), b, c, boundary condition (walls, top or plate),
  // L, grid, solver; sigma0 is the stress after the step. Γ, the initial state and the output
  // times are set by step_response.
  pde::Run run;
  double sigma_before = 0.0;  // stationary flow before the step (γ̇(sigma_before) > 0)

  // Throws std::invalid_argument naming the value: rate control (no stress to step), a
  // sigma_before that is not finite, ≤ 0 or has no flowing state, invalid run settings.
  void validate() const;
};

// Mean strain rate at `times` (> 0, strictly increasing) after the step for relaxation constant
// Gamma. Deterministic (no perturbation), so an optimiser sees a smooth function of Γ up to the
// solver's tolerances. Throws what pde::integrate throws.
[[nodiscard]] std::vector<double> step_response(const StepExperiment& experiment, double Gamma,
                                                const std::vector<double>& times);

}  // namespace rheochaos::fit

#pragma once
// Validation systems with exact invariants and published Lyapunov spectra, run by the same code
// as the model (`rheochaos lyapunov --system lorenz|lorenz96`):
//
//   Lorenz (1963)   ẋ = σ(y − x), ẏ = x(ρ − z) − y, ż = xy − βz.  At σ = 10, ρ = 28, β = 8/3:
//                   λ ≈ (0.906, 0, −14.57); tr J = −(σ + 1 + β) = −13.667 everywhere, so
//                   Σλ = −13.667 exactly.
//   Lorenz-96       ẋᵢ = (xᵢ₊₁ − xᵢ₋₂) xᵢ₋₁ − xᵢ + F, i cyclic mod N (N ≥ 4). tr J = −N, so
//                   Σλ = −N exactly (N = 40, F = 8: Σλ = −40, λ₁ ≈ 1.7).
#include <vector>

#include "rheochaos/analysis/dynamical_system.hpp"

namespace rheochaos::analysis {

// A system and a start on (or near) its attractor's basin.
struct ExampleSystem {
  DynamicalSystem system;
  std::vector<double> initial_state;
};

struct LorenzParameters {
  double sigma = 10.0, rho = 28.0, beta = 8.0 / 3.0;
};
// Starts at (1, 1, 1).
[[nodiscard]] ExampleSystem lorenz(const LorenzParameters& p = {});

// Starts at xᵢ = F with x₀ = F + 0.01. Throws std::invalid_argument for N < 4 or F not finite.
[[nodiscard]] ExampleSystem lorenz96(int size = 40, double forcing = 8.0);

}  // namespace rheochaos::analysis

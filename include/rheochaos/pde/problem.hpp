#pragma once
// The physics of a run, apart from how it is discretised and solved: the model (flow curve at
// φ, relaxation), the boundary condition with its drive (the imposed stress σ₀(t), or the
// imposed mean strain rate) and the initial state.
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "rheochaos/base/drive.hpp"
#include "rheochaos/model/boundary_condition.hpp"
#include "rheochaos/model/model_parameters.hpp"

namespace rheochaos::pde {

class SemiDiscreteSystem;

enum class InitialState {
  stationary_flow,  // σ = σ₀(t_start), w = bσ₀ (rate: σ solving γ̇(σ) = rate, nearest drive.value)
  jammed,           // σ = σ₀(t_start), w = γ̇₀(σ₀), γ̇ = 0 (not with rate control)
  profile,          // InitialCondition::sigma, w given at every node
};

enum class PerturbationKind {
  none,
  random,  // δσ_j = amplitude · ξ_j, ξ_j ~ N(0,1) from std::mt19937_64(seed), at unknown nodes
  mode,    // δσ = amplitude · φ_m(y): m-th eigenmode shape of the boundary condition
           //   walls sin(mπy/L) (m ≥ 1); top and plate (M → 0 limit shape) cos((m−½)πy/L)
           //   (m ≥ 1); rate cos(2πmy/L) (m ≥ 1)
};

// "none" | "random" | "mode"; throws std::invalid_argument naming the text otherwise.
[[nodiscard]] PerturbationKind parse_perturbation_kind(std::string_view name);
[[nodiscard]] std::string_view to_string(PerturbationKind kind);

struct Perturbation {
  PerturbationKind kind = PerturbationKind::random;
  double amplitude = 1e-3;  // absolute, in units of stress
  std::uint64_t seed = 1;
  int mode = 1;
  // Which field is perturbed: δσ only (w unchanged) unless w_ratio is set, then also
  // δw = w_ratio · δσ (lets a test start on an eigenvector of the linearisation).
  std::optional<double> w_ratio;
};

struct InitialCondition {
  InitialState state = InitialState::stationary_flow;
  std::vector<double> sigma, w;  // profile: one value per grid node (Discretisation::nodes())
  double plate_velocity = std::numeric_limits<double>::quiet_NaN();  // profile+plate; NaN: ∫γ̇
  Perturbation perturbation;
};

struct Problem {
  double phi = 0.7975;
  model::ModelParameters model;  // a(φ) law, b, c, Γ, negative_stress, relaxation_rate
  model::BoundaryCondition bc = model::BoundaryCondition::stress_both_walls;
  // The imposed stress σ₀(t) (walls, top, plate), > 0 over the run. Rate control: a constant
  // whose value is the hint that picks the initial stationary stress.
  base::Drive drive = base::Drive::constant(0.17);
  // Imposed mean γ̇ (rate only), > 0. Rate control needs no extra unknown: with periodic y,
  // Σ_j ω_j ∂ₜγ̇_j = Σ_j ω_j (∂ᵧ²σ)_j = 0 exactly, so the mean strain rate of the initial state
  // is an invariant of the semi-discrete system and the mean stress follows from the local
  // equations (the "Lagrange multiplier" is eliminated). BDF keeps this nonlinear invariant to
  // the integration tolerance. `rate` fixes the stationary initial state (σ solving γ̇(σ) = rate,
  // the root nearest drive.value); with a profile initial condition the profile's mean rate is kept.
  double rate = std::numeric_limits<double>::quiet_NaN();
  double plate_mass = 1.0;  // M per unit area (plate only), > 0
  InitialCondition initial;

  // Throws std::invalid_argument with a one-line message naming the offending value. The
  // checks that need the run's time window (σ₀ > 0 throughout, a flowing start at t_start)
  // are in validate_over.
  void validate() const;
  // validate() plus: σ₀(t) > 0 on [t_start, t_end] and, for a flowing start, γ̇(σ₀(t_start)) > 0.
  void validate_over(double t_start, double t_end) const;
};

// The initial unknowns of `problem` on `system` at time t_start (before any resume).
// Throws std::invalid_argument for a profile of the wrong size or a flowing start where no flow
// exists.
[[nodiscard]] std::vector<double> initial_state(const Problem& problem, const SemiDiscreteSystem& system,
                                                double t_start = 0.0);

}  // namespace rheochaos::pde

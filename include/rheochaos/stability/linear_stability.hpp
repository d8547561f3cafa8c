#pragma once
// Linear stability of the homogeneous stationary states of
//   ∂ₜγ̇ = ∂ᵧ²σ,  γ̇ = γ̇₀(σ) − w,  ∂ₜw = −R(γ̇)(w − bσ)
// to modes e^{Ωt + iky}. The local equations linearised about the state (model::LocalDynamics,
// chain rule to σ) read  m δσ̇ = ∂ᵧ²δσ + δẇ,  δẇ = f_σ δσ + f_w δw  with m = dγ̇₀/dσ, so
//   m Ω² + (k² − f_σ − m f_w) Ω − k² f_w = 0.
// With g = γ̇(σ), g' = dγ̇/dσ, r = g/Γ this is, for
//   stationary flow (w = bσ; f_σ = r b, f_w = −r):  m Ω² + (r g' + k²) Ω + r k² = 0
//   jammed state (γ̇ = 0, w = γ̇₀; literal rate, q = g/Γ; f_σ = −q m, f_w = q):
//                                                   m Ω² + k² Ω − k² g/Γ = 0
// Flow is unstable for k² < k_c² = f_σ + m f_w = g|g'|/Γ where g' < 0; the jammed state is stable
// iff g < 0. Flow has γ̇ > 0, where every relaxation rate is R = γ̇/Γ: its stability is the same
// for all. The jammed state γ̇ = 0 is a kink of |γ̇| and max(γ̇, 0): it is linearised for the
// literal rate, as in the paper, and for braked where g < 0 (w = γ̇₀ < bσ, where braked is
// literal on both sides of γ̇ = 0).
#include <complex>
#include <optional>

#include "rheochaos/model/boundary_condition.hpp"
#include "rheochaos/model/flow_curve.hpp"
#include "rheochaos/model/local_dynamics.hpp"

namespace rheochaos::stability {

using Complex = std::complex<double>;

enum class StationaryState { flow, jammed };

// The local equations linearised about a homogeneous stationary state at stress σ, in σ.
struct StateLinearisation {
  double sigma = 0.0, w = 0.0, gdot = 0.0;
  double mass = 0.0;        // m = dγ̇₀/dσ
  double wdot_sigma = 0.0;  // f_σ = ∂ẇ/∂σ
  double wdot_w = 0.0;      // f_w = ∂ẇ/∂w
};

// Throws std::invalid_argument for σ ≤ 0, flow where γ̇(σ) ≤ 0, or the jammed state of a
// relaxation rate other than literal (not differentiable there; braked only where g ≥ 0).
[[nodiscard]] StateLinearisation linearise_state(const model::LocalDynamics& dynamics,
                                                 StationaryState state, double sigma);

// The two roots of one dispersion relation. `hydrodynamic` is the branch that vanishes as
// k → 0 (momentum conservation; the root of smaller modulus, Im ≥ 0 for a complex pair),
// `relaxational` the microstructure branch, → −r g'/m at k → 0 for flow.
struct GrowthRates {
  Complex hydrodynamic;
  Complex relaxational;
  [[nodiscard]] double max_real() const { return std::max(hydrodynamic.real(), relaxational.real()); }
};

// The roots of the dispersion relation above at wavenumber k ≥ 0.
[[nodiscard]] GrowthRates growth_rates(const StateLinearisation& state, double k);

// Requires a flowing stationary state: σ > 0 and γ̇(σ) > 0 (throws std::invalid_argument
// otherwise), Γ > 0 and k ≥ 0.
[[nodiscard]] GrowthRates flow_growth_rates(const model::LocalDynamics& dynamics, double sigma, double k);
// The jammed state exists at every σ > 0; requires the literal relaxation rate.
[[nodiscard]] GrowthRates jammed_growth_rates(const model::LocalDynamics& dynamics, double sigma, double k);
// k_c = (f_σ + m f_w)^½ = (g|g'|/Γ)^½ where flow exists and g' < 0, else 0 (no unstable band).
[[nodiscard]] double critical_wavenumber(const model::LocalDynamics& dynamics, double sigma);
// Angular frequency |Im Ω| of the flow mode at k = k_c, where Re Ω crosses 0 (nullopt if
// stable): ω² = −k_c² f_w/m = g k_c²/(Γ m).
[[nodiscard]] std::optional<double> onset_frequency(const model::LocalDynamics& dynamics, double sigma);

// The same for the paper's literal relaxation rate γ̇/Γ (Γ > 0).
[[nodiscard]] GrowthRates flow_growth_rates(const model::FlowCurve& fc, double Gamma, double sigma,
                                            double k);
[[nodiscard]] GrowthRates jammed_growth_rates(const model::FlowCurve& fc, double Gamma,
                                              double sigma, double k);
[[nodiscard]] double critical_wavenumber(const model::FlowCurve& fc, double Gamma, double sigma);
[[nodiscard]] std::optional<double> onset_frequency(const model::FlowCurve& fc, double Gamma,
                                                    double sigma);

// The lowest wavenumber a perturbation may have in a system of length L:
//   walls π/L;  top π/(2L);  plate: lowest root of cot(kL) = M k (M = plate mass per unit area);
//   rate 0 — the homogeneous mode is allowed, with ⟨γ̇⟩ held fixed only its relaxational
//   branch remains (it is unstable wherever g' < 0, at every L).
[[nodiscard]] double lowest_wavenumber(model::BoundaryCondition bc, double length,
                                       double plate_mass = 0.0);
// The system size above which stationary flow with critical wavenumber k_c is unstable:
// walls π/k_c; top π/(2k_c); plate atan(1/(M k_c))/k_c; rate 0. nullopt if k_c = 0.
[[nodiscard]] std::optional<double> critical_length(model::BoundaryCondition bc, double k_c,
                                                    double plate_mass = 0.0);

// Roots of A Ω² + B Ω + C = 0 (A ≠ 0, real coefficients) ordered as GrowthRates.
[[nodiscard]] GrowthRates quadratic_growth_rates(double A, double B, double C);

}  // namespace rheochaos::stability

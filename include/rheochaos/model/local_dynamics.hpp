#pragma once
// The σ–w model's local equations at one node, written once. Every solver derives from these:
// the semi-discrete system (right-hand side, residual, Jacobians), the linear stability of the
// stationary states and their discrete spectrum, and (later) the tangent dynamics and fits.
//
// In the odd variable s (σ = s|s|, see flow_curve.hpp), with w the microstructure:
//   γ̇(s, w) = a s + c s|s|³ − w                  (flow curve γ̇₀(σ) minus w)
//   m(s)    = ∂γ̇/∂s = a + 4c|s|³                 (the "mass factor" of m ∂ₜs − ∂ₜw = ∂ᵧ²σ)
//   ẇ(s, w) = −R(γ̇)(w − bσ)                      (relaxation towards w* = bσ)
// with the relaxation rate R(γ̇) of RelaxationRate:
//   literal   R = γ̇/Γ          (the paper; anti-relaxes where γ̇ < 0)
//   absolute  R = |γ̇|/Γ
//   positive  R = max(γ̇, 0)/Γ  (no rearrangement without forward shear)
//   braked    R = γ̇/Γ, except R = |γ̇|/Γ where γ̇ < 0 and w > bσ: the literal rate wherever it
//             relaxes, and where γ̇ < 0 always ẇ = −(|γ̇|/Γ)|w − bσ| ≤ 0, which raises γ̇ = γ̇₀ − w
//             back towards 0 — friction stops flow but never drives it backward. It equals
//             literal at the stable jammed states (w = γ̇₀(σ) < bσ) and on every flowing state.
// At γ̇ = 0, where |γ̇| and max(γ̇, 0) have a kink, dR/dγ̇ is the mean of the one-sided slopes —
// what a central difference quotient gives: absolute 0, positive 1/(2Γ), braked 1/Γ where
// w < bσ and 0 where w > bσ; at w = bσ with γ̇ < 0, braked's R is the mean 0 of its two sides.
// (Newton iterations use it; the linear stability of the jammed state γ̇ = 0 is that of
// `literal`, which braked shares at the stable jammed states.)
//
// Stationary homogeneous states: flow w = bσ (γ̇ = γ̇(σ), the flow curve) and, at every σ, the
// jammed state γ̇ = 0, w = γ̇₀(σ).
#include <cmath>
#include <string>

#include "rheochaos/model/flow_curve.hpp"
#include "rheochaos/model/model_parameters.hpp"

namespace rheochaos::model {

// The local equations and their state derivatives at one node (s, w).
struct LocalLinearisation {
  double sigma = 0.0;       // σ = s|s|
  double gdot = 0.0;        // γ̇
  double mass = 0.0;        // m = ∂γ̇/∂s = a + 4c|s|³ (∂γ̇/∂w = −1)
  double mass_slope = 0.0;  // dm/ds = 12c s|s|
  double rate = 0.0;        // R(γ̇)
  double rate_slope = 0.0;  // dR/dγ̇
  double wdot = 0.0;        // ẇ
  double wdot_s = 0.0;      // ∂ẇ/∂s at fixed w
  double wdot_w = 0.0;      // ∂ẇ/∂w at fixed s
};

// ∂/∂a, ∂/∂b, ∂/∂c, ∂/∂Γ of one local quantity at fixed (s, w) (fits need these).
struct ParameterGradient {
  double a = 0.0, b = 0.0, c = 0.0, Gamma = 0.0;
};

struct LocalSensitivities {
  ParameterGradient gdot, mass, mass_slope, rate, wdot;
};

// ds/dσ = 1/(2|s|), the chain rule from s to σ. |s| is floored at 1e-150, so at σ = 0 — where
// dγ̇₀/dσ = m/(2|s|) diverges for a > 0 — derivatives in σ stay finite (and huge).
[[nodiscard]] inline double ds_dsigma(double s) {
  const double abs_s = std::fabs(s);
  return 0.5 / (abs_s > 1e-150 ? abs_s : 1e-150);
}

class LocalDynamics {
 public:
  // Throws std::invalid_argument naming the value if the flow curve is invalid (b < 0, c ≤ 0,
  // not finite) or Γ is not finite and > 0.
  LocalDynamics(FlowCurve fc, double Gamma, RelaxationRate relaxation);
  // The local dynamics of p at packing fraction φ (throws if φ is outside p's a(φ) law).
  [[nodiscard]] static LocalDynamics at(const ModelParameters& p, double phi);

  [[nodiscard]] const FlowCurve& flow_curve() const { return fc_; }
  [[nodiscard]] double Gamma() const { return Gamma_; }
  [[nodiscard]] RelaxationRate relaxation_rate() const { return relaxation_; }

  [[nodiscard]] double strain_rate(double s, double w) const {
    return fc_.frictionless_strain_rate_s(s) - w;
  }
  [[nodiscard]] double mass(double s) const { return fc_.frictionless_slope_s(s); }
  [[nodiscard]] double mass_slope(double s) const { return 12.0 * fc_.c * s * std::fabs(s); }

  // R(γ̇) and dR/dγ̇ at the excess w − bσ (see above for γ̇ = 0; only braked depends on the
  // excess, and only on its sign).
  [[nodiscard]] double relaxation(double gdot, double excess) const;
  [[nodiscard]] double relaxation_slope(double gdot, double excess) const;

  // ẇ = −R(γ̇(s, w))(w − bσ).
  [[nodiscard]] double microstructure_rate(double s, double w) const {
    const double excess = w - fc_.b * odd_square(s);
    return -relaxation(strain_rate(s, w), excess) * excess;
  }

  [[nodiscard]] LocalLinearisation linearise(double s, double w) const;
  [[nodiscard]] LocalSensitivities parameter_derivatives(double s, double w) const;

  // The homogeneous stationary states' microstructure at stress σ: flow w = bσ, jammed
  // w = γ̇₀(σ) (γ̇ = 0).
  [[nodiscard]] double flowing_microstructure(double sigma) const { return fc_.b * sigma; }
  [[nodiscard]] double jammed_microstructure(double sigma) const {
    return fc_.frictionless_strain_rate_s(odd_sqrt(sigma));
  }

  // "Gamma=…, relaxation=…" for messages.
  [[nodiscard]] std::string description() const;

 private:
  FlowCurve fc_;
  double Gamma_;
  RelaxationRate relaxation_;
};

// ---- inline: the hot path of every right-hand side ----

inline double LocalDynamics::relaxation(double gdot, double excess) const {
  switch (relaxation_) {
    case RelaxationRate::literal: return gdot / Gamma_;
    case RelaxationRate::absolute: return std::fabs(gdot) / Gamma_;
    case RelaxationRate::positive: return (gdot > 0 ? gdot : 0.0) / Gamma_;
    case RelaxationRate::braked:
      if (gdot >= 0 || excess < 0) return gdot / Gamma_;
      return excess > 0 ? -gdot / Gamma_ : 0.0;
  }
  return 0.0;
}

inline double LocalDynamics::relaxation_slope(double gdot, double excess) const {
  switch (relaxation_) {
    case RelaxationRate::literal: return 1.0 / Gamma_;
    case RelaxationRate::absolute: return (gdot > 0 ? 1.0 : (gdot < 0 ? -1.0 : 0.0)) / Gamma_;
    case RelaxationRate::positive: return (gdot > 0 ? 1.0 : (gdot < 0 ? 0.0 : 0.5)) / Gamma_;
    case RelaxationRate::braked:
      if (excess < 0) return 1.0 / Gamma_;
      if (excess == 0) return (gdot > 0 ? 1.0 : (gdot < 0 ? 0.0 : 0.5)) / Gamma_;
      return (gdot > 0 ? 1.0 : (gdot < 0 ? -1.0 : 0.0)) / Gamma_;
  }
  return 0.0;
}

inline LocalLinearisation LocalDynamics::linearise(double s, double w) const {
  LocalLinearisation l;
  l.sigma = odd_square(s);
  l.gdot = strain_rate(s, w);
  l.mass = mass(s);
  l.mass_slope = mass_slope(s);
  const double excess = w - fc_.b * l.sigma;
  l.rate = relaxation(l.gdot, excess);
  l.rate_slope = relaxation_slope(l.gdot, excess);
  const double dsigma_ds = 2.0 * std::fabs(s);
  l.wdot = -l.rate * excess;
  // ẇ depends on s through γ̇ (∂γ̇/∂s = m) and through bσ; on w through γ̇ (∂γ̇/∂w = −1) and w.
  l.wdot_s = -l.rate_slope * l.mass * excess + l.rate * fc_.b * dsigma_ds;
  l.wdot_w = l.rate_slope * excess - l.rate;
  return l;
}

}  // namespace rheochaos::model

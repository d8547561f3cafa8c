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
// Brake width ε (braked only; 0 = the sharp rate above). Braked's flux F = R·(w − bσ) is
// F = γ̇e − 2 min(γ̇, 0) max(e, 0) with e = w − bσ: the literal γ̇e plus a correction in the
// quadrant γ̇ < 0, e > 0, with kinks along its two edges. Its Jacobian jumps there (∂ẇ/∂γ̇ by
// 2e/Γ, ∂ẇ/∂e by 2|γ̇|/Γ), which costs a tangent-linear integration (Lyapunov exponents) many
// tiny steps at every crossing of every node: the tangent's error sees a jump in its own
// derivative, the state only a jump in its second. ε > 0 rounds the kinks: min and max are
// written with |x|, and |x| is replaced inside |x| < ε by the quartic ε(3/8 + 3r²/4 − r⁴/8),
// r = x/ε, which meets |x| with two continuous derivatives. F is then C², and
//   - F is unchanged (literal, exactly) wherever γ̇ ≥ ε or e ≤ −ε: every flowing state with
//     γ̇ ≥ ε and every jammed state with w ≤ bσ − ε keep their values and their linearisation;
//   - where γ̇ < 0 still F ≥ 0, i.e. ẇ ≤ 0: backward flow is braked, never driven;
//   - F → braked's as ε → 0: Γ|F − F_sharp| ≤ (3ε/8)(|γ̇| + |e| + ε).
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
  double rate = 0.0;        // R(γ̇) (the sharp rate: a brake width enters ẇ and its derivatives only)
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
  // brake_width > 0 (braked only) rounds braked's corners (below). Also throws for a negative or
  // non-finite width, or a width with another rate.
  LocalDynamics(FlowCurve fc, double Gamma, RelaxationRate relaxation, double brake_width = 0.0);
  // The local dynamics of p at packing fraction φ (throws if φ is outside p's a(φ) law).
  [[nodiscard]] static LocalDynamics at(const ModelParameters& p, double phi);

  [[nodiscard]] const FlowCurve& flow_curve() const { return fc_; }
  [[nodiscard]] double Gamma() const { return Gamma_; }
  [[nodiscard]] RelaxationRate relaxation_rate() const { return relaxation_; }
  [[nodiscard]] double brake_width() const { return brake_width_; }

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
    const double gdot = strain_rate(s, w);
    if (in_rounded_corner(gdot, excess)) return -relaxation_flux(gdot, excess).value;
    return -relaxation(gdot, excess) * excess;
  }

  // F = R(γ̇)(w − bσ), so that ẇ = −F, and its partial derivatives in γ̇ and the excess e = w − bσ
  // (with a brake width, F is the rounded one; see above).
  struct Flux {
    double value = 0.0, d_gdot = 0.0, d_excess = 0.0;
  };
  [[nodiscard]] Flux relaxation_flux(double gdot, double excess) const;
  // Where a brake width changes braked's F: γ̇ < ε and e > −ε (never without a width).
  [[nodiscard]] bool in_rounded_corner(double gdot, double excess) const {
    return brake_width_ > 0 && gdot < brake_width_ && excess > -brake_width_;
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
  double brake_width_ = 0.0;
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

namespace detail {
// |x| smoothed inside |x| < width by the quartic that joins it with two continuous derivatives.
struct SmoothAbs {
  double value, slope;
};
inline SmoothAbs smooth_abs(double x, double width) {
  const double ax = std::fabs(x);
  if (ax >= width) return {ax, x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0)};
  const double r = x / width, r2 = r * r;
  return {width * (3.0 / 8.0 + r2 * (0.75 - r2 / 8.0)), r * (1.5 - 0.5 * r2)};
}
}  // namespace detail

inline LocalDynamics::Flux LocalDynamics::relaxation_flux(double gdot, double excess) const {
  if (in_rounded_corner(gdot, excess)) {
    // braked is F = γ̇e − 2 min(γ̇, 0) max(e, 0); with min and max through the rounded |x|.
    const auto g = detail::smooth_abs(gdot, brake_width_), e = detail::smooth_abs(excess, brake_width_);
    const double neg_g = 0.5 * (gdot - g.value), pos_e = 0.5 * (excess + e.value);
    const double dneg_g = 0.5 * (1.0 - g.slope), dpos_e = 0.5 * (1.0 + e.slope);
    return {(gdot * excess - 2.0 * neg_g * pos_e) / Gamma_, (excess - 2.0 * dneg_g * pos_e) / Gamma_,
            (gdot - 2.0 * neg_g * dpos_e) / Gamma_};
  }
  const double R = relaxation(gdot, excess);
  return {R * excess, relaxation_slope(gdot, excess) * excess, R};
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
  // ẇ depends on s through γ̇ (∂γ̇/∂s = m) and through bσ; on w through γ̇ (∂γ̇/∂w = −1) and w.
  if (in_rounded_corner(l.gdot, excess)) {
    const Flux f = relaxation_flux(l.gdot, excess);
    l.wdot = -f.value;
    l.wdot_s = -f.d_gdot * l.mass + f.d_excess * fc_.b * dsigma_ds;
    l.wdot_w = f.d_gdot - f.d_excess;
  } else {  // the same values in the sharp rate's own arithmetic (results stay bit for bit)
    l.wdot = -l.rate * excess;
    l.wdot_s = -l.rate_slope * l.mass * excess + l.rate * fc_.b * dsigma_ds;
    l.wdot_w = l.rate_slope * excess - l.rate;
  }
  return l;
}

}  // namespace rheochaos::model

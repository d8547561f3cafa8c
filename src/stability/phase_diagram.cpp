#include "rheochaos/stability/phase_diagram.hpp"

#include <cmath>
#include <stdexcept>

#include "rheochaos/stability/linear_stability.hpp"
#include "rheochaos/model/critical_coefficients.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/numerics/roots.hpp"

namespace rheochaos::stability {
namespace {

void validate(const FiniteSystem& f) {
  base::require_positive("L", f.length);
  base::require_non_negative("plate mass M", f.plate_mass);
}

// The part of the time-dependent window [lo, hi] where the band of unstable wavenumbers
// reaches below k_min: g|g'|/Γ > k_min². g|g'| vanishes at both ends of the window and has a
// single maximum inside, so the set is one interval around it (or empty).
std::optional<Interval> finite_size_window(const model::LocalDynamics& dynamics, Interval window,
                                           double k_min) {
  const double threshold = k_min * k_min;
  if (threshold == 0.0) return window;
  // Work in s = σ^½, where the window's edges are simple roots of polynomials.
  const double s_lo = std::sqrt(window.lo), s_hi = std::sqrt(window.hi);
  const auto excess = [&](double s) {
    const double sigma = s * s;
    if (sigma <= 0.0) return -threshold;  // g' → +∞ at σ → 0⁺ (a > 0): no instability there
    const double k_c = critical_wavenumber(dynamics, sigma);
    return k_c * k_c - threshold;
  };
  // Locate the maximum by a coarse scan, then refine with Brent's minimiser.
  constexpr int samples = 64;
  int best = 1;
  double best_value = -INFINITY;
  for (int i = 1; i < samples; ++i) {
    const double value = excess(s_lo + (s_hi - s_lo) * i / samples);
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  const double step = (s_hi - s_lo) / samples;
  const double bracket_lo = s_lo + (best - 1) * step, bracket_hi = s_lo + (best + 1) * step;
  double s_peak = s_lo + best * step;
  if (best_value > excess(bracket_lo) && best_value > excess(bracket_hi)) {
    s_peak = numerics::find_minimum([&](double s) { return -excess(s); }, bracket_lo, s_peak,
                                    bracket_hi);
  }
  if (!(excess(s_peak) > 0)) return std::nullopt;
  const double left = numerics::find_root(excess, s_lo, s_peak);
  const double right = numerics::find_root(excess, s_peak, s_hi);
  return Interval{left * left, right * right};
}

}  // namespace

std::string_view to_string(Regime r) {
  switch (r) {
    case Regime::inertial_flow: return "inertial-flow";
    case Regime::plastic_flow: return "plastic-flow";
    case Regime::time_dependent: return "time-dependent";
    case Regime::jammed: return "jammed";
    case Regime::finite_size_stable_flow: return "finite-size-stable-flow";
  }
  return "?";
}

PhaseBoundaries phase_boundaries(const model::ModelParameters& p, double phi,
                                 const std::optional<FiniteSystem>& finite) {
  p.validate();
  if (finite) validate(*finite);
  const model::FlowCurve fc = p.flow_curve(phi);
  PhaseBoundaries out;
  out.phi = phi;
  out.a = fc.a;
  out.unstable_flow = unstable_stress_interval(fc);
  out.jammed = negative_rate_interval(fc);
  if (out.unstable_flow) {
    Interval td = *out.unstable_flow;
    // The flow curve's minimum lies inside the unstable window; where it dips below zero the
    // jammed window starts inside the unstable one and cuts it off.
    if (out.jammed) td.hi = std::min(td.hi, out.jammed->lo);
    if (td.hi > td.lo) out.time_dependent = td;
  }
  if (finite && out.time_dependent) {
    const double k_min = lowest_wavenumber(finite->bc, finite->length, finite->plate_mass);
    out.time_dependent_finite =
        finite_size_window(model::LocalDynamics(fc, p.Gamma, p.relaxation_rate, p.effective_brake_width()),
                           *out.time_dependent, k_min);
  }
  return out;
}

std::vector<PhaseBoundaries> phase_boundaries(const model::ModelParameters& p,
                                              const std::vector<double>& phis,
                                              const std::optional<FiniteSystem>& finite) {
  std::vector<PhaseBoundaries> out;
  out.reserve(phis.size());
  for (double phi : phis) out.push_back(phase_boundaries(p, phi, finite));
  return out;
}

Regime classify(const model::ModelParameters& p, double phi, double sigma,
                const std::optional<FiniteSystem>& finite) {
  base::require_positive("sigma", sigma);
  const PhaseBoundaries bounds = phase_boundaries(p, phi, finite);
  if (bounds.jammed && bounds.jammed->contains(sigma)) return Regime::jammed;
  if (bounds.time_dependent && bounds.time_dependent->contains(sigma)) {
    if (!finite) return Regime::time_dependent;
    if (bounds.time_dependent_finite && bounds.time_dependent_finite->contains(sigma)) {
      return Regime::time_dependent;
    }
    return Regime::finite_size_stable_flow;
  }
  const double split = bounds.unstable_flow ? bounds.unstable_flow->lo
                                            : model::critical_stress(p.b, p.c);
  return sigma < split ? Regime::inertial_flow : Regime::plastic_flow;
}

}  // namespace rheochaos::stability

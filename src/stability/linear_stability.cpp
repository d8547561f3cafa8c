#include "rheochaos/stability/linear_stability.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/numerics/roots.hpp"

namespace rheochaos::stability {
namespace {

using base::format_value;

model::LocalDynamics literal(const model::FlowCurve& fc, double Gamma) {
  return {fc, Gamma, model::RelaxationRate::literal};
}

}  // namespace

StateLinearisation linearise_state(const model::LocalDynamics& dynamics, StationaryState state,
                                   double sigma) {
  base::require_positive("sigma", sigma);
  const double s = model::odd_sqrt(sigma);
  const double w = state == StationaryState::flow ? dynamics.flowing_microstructure(sigma)
                                                  : dynamics.jammed_microstructure(sigma);
  const model::LocalLinearisation l = dynamics.linearise(s, w);
  if (state == StationaryState::flow && !(l.gdot > 0)) {
    throw std::invalid_argument("no stationary flow at sigma = " + format_value(sigma) +
                                ": the flow curve gives gdot = " + format_value(l.gdot) + " <= 0");
  }
  // braked is literal near a jammed state with w < bσ (γ̇(σ) < 0); elsewhere γ̇ = 0 is a kink.
  const auto rate = dynamics.relaxation_rate();
  const bool smooth = rate == model::RelaxationRate::literal ||
                      (rate == model::RelaxationRate::braked && w < dynamics.flowing_microstructure(sigma));
  if (state == StationaryState::jammed && !smooth) {
    throw std::invalid_argument(std::string("the jammed state (gdot = 0) at sigma = ") + format_value(sigma) +
                                " is a kink of the relaxation rate '" + model::to_string(rate) +
                                "': its linear stability is defined for the literal rate (and braked where gdot(sigma) < 0)");
  }
  const double ds_dsigma = model::ds_dsigma(s);
  return {sigma, w, l.gdot, l.mass * ds_dsigma, l.wdot_s * ds_dsigma, l.wdot_w};
}

GrowthRates growth_rates(const StateLinearisation& state, double k) {
  base::require_non_negative("k", k);
  const double k2 = k * k;
  return quadratic_growth_rates(state.mass, k2 - state.wdot_sigma - state.mass * state.wdot_w,
                                -k2 * state.wdot_w);
}

GrowthRates quadratic_growth_rates(double A, double B, double C) {
  const double discriminant = B * B - 4 * A * C;
  if (discriminant >= 0) {
    // Numerically stable pair: q/A and C/q, the latter small when C is (k → 0).
    const double q = -0.5 * (B + std::copysign(std::sqrt(discriminant), B));
    if (q == 0.0) return {0.0, 0.0};
    Complex small = C / q, large = q / A;
    if (std::abs(small) > std::abs(large)) std::swap(small, large);
    return {small, large};
  }
  const double re = -B / (2 * A), im = std::sqrt(-discriminant) / (2 * A);
  return {{re, im}, {re, -im}};
}

GrowthRates flow_growth_rates(const model::LocalDynamics& dynamics, double sigma, double k) {
  base::require_non_negative("k", k);
  return growth_rates(linearise_state(dynamics, StationaryState::flow, sigma), k);
}

GrowthRates jammed_growth_rates(const model::LocalDynamics& dynamics, double sigma, double k) {
  base::require_non_negative("k", k);
  return growth_rates(linearise_state(dynamics, StationaryState::jammed, sigma), k);
}

double critical_wavenumber(const model::LocalDynamics& dynamics, double sigma) {
  base::require_positive("sigma", sigma);
  const double s = model::odd_sqrt(sigma);
  if (!(dynamics.strain_rate(s, dynamics.flowing_microstructure(sigma)) > 0)) return 0.0;
  const StateLinearisation flow = linearise_state(dynamics, StationaryState::flow, sigma);
  const double k_c2 = flow.wdot_sigma + flow.mass * flow.wdot_w;
  return k_c2 > 0 ? std::sqrt(k_c2) : 0.0;
}

std::optional<double> onset_frequency(const model::LocalDynamics& dynamics, double sigma) {
  const double k_c = critical_wavenumber(dynamics, sigma);
  if (k_c == 0.0) return std::nullopt;
  const StateLinearisation flow = linearise_state(dynamics, StationaryState::flow, sigma);
  return std::sqrt(-k_c * k_c * flow.wdot_w / flow.mass);
}

GrowthRates flow_growth_rates(const model::FlowCurve& fc, double Gamma, double sigma, double k) {
  return flow_growth_rates(literal(fc, Gamma), sigma, k);
}

GrowthRates jammed_growth_rates(const model::FlowCurve& fc, double Gamma, double sigma, double k) {
  return jammed_growth_rates(literal(fc, Gamma), sigma, k);
}

double critical_wavenumber(const model::FlowCurve& fc, double Gamma, double sigma) {
  return critical_wavenumber(literal(fc, Gamma), sigma);
}

std::optional<double> onset_frequency(const model::FlowCurve& fc, double Gamma, double sigma) {
  return onset_frequency(literal(fc, Gamma), sigma);
}

double lowest_wavenumber(model::BoundaryCondition bc, double length, double plate_mass) {
  base::require_positive("L", length);
  base::require_non_negative("plate mass M", plate_mass);
  constexpr double pi = std::numbers::pi;
  switch (bc) {
    case model::BoundaryCondition::stress_both_walls: return pi / length;
    case model::BoundaryCondition::stress_top: return pi / (2 * length);
    case model::BoundaryCondition::massive_plate: {
      if (plate_mass == 0.0) return pi / (2 * length);
      const double k_max = pi / (2 * length);
      return numerics::find_root(
          [&](double k) { return std::cos(k * length) - plate_mass * k * std::sin(k * length); },
          0.0, k_max);
    }
    case model::BoundaryCondition::periodic_rate: return 0.0;
  }
  throw std::logic_error("unknown boundary condition");
}

std::optional<double> critical_length(model::BoundaryCondition bc, double k_c, double plate_mass) {
  base::require_non_negative("k_c", k_c);
  base::require_non_negative("plate mass M", plate_mass);
  if (k_c == 0.0) return std::nullopt;
  constexpr double pi = std::numbers::pi;
  switch (bc) {
    case model::BoundaryCondition::stress_both_walls: return pi / k_c;
    case model::BoundaryCondition::stress_top: return pi / (2 * k_c);
    case model::BoundaryCondition::massive_plate:
      return (plate_mass == 0.0 ? pi / 2 : std::atan(1.0 / (plate_mass * k_c))) / k_c;
    case model::BoundaryCondition::periodic_rate: return 0.0;
  }
  throw std::logic_error("unknown boundary condition");
}

}  // namespace rheochaos::stability

#include "rheochaos/model/flow_curve.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::model {
namespace {

void require_admissible(const FlowCurve& fc, double sigma) {
  if (!std::isfinite(sigma)) {
    throw std::invalid_argument("stress sigma = " + base::format_value(sigma) + " is not finite");
  }
  if (sigma < 0 && fc.negative_stress == NegativeStress::reject) {
    throw std::domain_error("stress sigma = " + base::format_value(sigma) +
                            " < 0 is outside the literal model (sigma^1/2 undefined); "
                            "use the odd extension to continue it");
  }
}

}  // namespace

double odd_sqrt(double sigma) { return std::copysign(std::sqrt(std::fabs(sigma)), sigma); }

double FlowCurve::frictionless_strain_rate(double sigma) const {
  require_admissible(*this, sigma);
  return a * odd_sqrt(sigma) + c * sigma * std::fabs(sigma);
}

double FlowCurve::strain_rate(double sigma) const {
  return frictionless_strain_rate(sigma) - b * sigma;
}

double FlowCurve::frictionless_slope(double sigma) const {
  require_admissible(*this, sigma);
  const double abs_sigma = std::fabs(sigma);
  return 0.5 * a / std::sqrt(abs_sigma) + 2.0 * c * abs_sigma;
}

double FlowCurve::strain_rate_slope(double sigma) const { return frictionless_slope(sigma) - b; }

double FlowCurve::strain_rate_curvature(double sigma) const {
  require_admissible(*this, sigma);
  const double abs_sigma = std::fabs(sigma);
  const double curvature = -0.25 * a / (abs_sigma * std::sqrt(abs_sigma)) + 2.0 * c;
  return sigma < 0 ? -curvature : curvature;
}

void FlowCurve::validate() const {
  base::require_finite("a", a);
  base::require_finite("b", b);
  base::require_finite("c", c);
  if (b < 0) throw std::invalid_argument("b = " + base::format_value(b) + " must be >= 0");
  if (c <= 0) throw std::invalid_argument("c = " + base::format_value(c) + " must be > 0");
}

}  // namespace rheochaos::model

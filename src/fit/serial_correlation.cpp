#include "rheochaos/fit/serial_correlation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rheochaos::fit {

SerialCorrelation ar1_serial_correlation(std::span<const double> jacobian, std::span<const double> residuals) {
  const std::size_t n = residuals.size();
  if (jacobian.size() != n) {
    throw std::invalid_argument("serial correlation: " + std::to_string(jacobian.size()) + " Jacobian entries for " +
                                std::to_string(n) + " residuals");
  }
  if (n < 3) throw std::invalid_argument("serial correlation: " + std::to_string(n) + " residuals (need at least 3)");
  double jj = 0.0, rr = 0.0, r1 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    jj += jacobian[i] * jacobian[i];
    rr += residuals[i] * residuals[i];
    if (i + 1 < n) r1 += residuals[i] * residuals[i + 1];
  }
  if (!(jj > 0.0)) throw std::invalid_argument("serial correlation: the Jacobian is zero (the parameter is undetermined)");
  SerialCorrelation s;
  const double raw = rr > 0.0 ? r1 / rr : 0.0;
  s.lag1 = std::clamp(raw + (1.0 + 3.0 * raw) / static_cast<double>(n), -0.99, 0.99);
  const double rho = s.lag1;
  s.correlation_samples = (1.0 + rho) / (1.0 - rho);
  // Σ_l ρ^l Σ_i J_i J_{i+l}, until ρ^l no longer matters.
  double ratio = 1.0, power = 1.0;
  for (std::size_t l = 1; l < n; ++l) {
    power *= rho;
    if (std::fabs(power) < 1e-12) break;
    double jl = 0.0;
    for (std::size_t i = 0; i + l < n; ++i) jl += jacobian[i] * jacobian[i + l];
    ratio += 2.0 * power * jl / jj;
  }
  s.variance_ratio = std::max(ratio, 0.0);
  return s;
}

}  // namespace rheochaos::fit

#include "rheochaos/fit/model_units.hpp"

#include <cmath>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::fit {

double ModelUnits::model_a(double a) const { return a * std::sqrt(stress) / rate; }

ModelUnits model_units(double b, double c, std::optional<double> density) {
  if (!(b > 0.0) || !std::isfinite(b)) {
    throw std::invalid_argument("b = " + base::format_value(b) +
                                ": the model's units (b = c = 1) need b > 0 (a fit with b at its bound 0 has none)");
  }
  if (!(c > 0.0) || !std::isfinite(c)) {
    throw std::invalid_argument("c = " + base::format_value(c) + ": the model's units (b = c = 1) need c > 0");
  }
  ModelUnits u;
  u.stress = b / c;
  u.rate = b * b / c;
  u.time = 1.0 / u.rate;
  if (density) {
    base::require_positive("density", *density);
    u.density = density;
    u.length = std::sqrt(u.stress / *density) / u.rate;
    u.plate_mass = *density * u.length;
  }
  return u;
}

}  // namespace rheochaos::fit

#include "rheochaos/analysis/test_systems.hpp"

#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {

ExampleSystem lorenz(const LorenzParameters& p) {
  base::require_finite("lorenz sigma", p.sigma);
  base::require_finite("lorenz rho", p.rho);
  base::require_finite("lorenz beta", p.beta);
  DynamicalSystem d;
  d.name = "lorenz";
  d.size = 3;
  d.rhs = [p](double, const double* u, double* f) {
    f[0] = p.sigma * (u[1] - u[0]);
    f[1] = u[0] * (p.rho - u[2]) - u[1];
    f[2] = u[0] * u[1] - p.beta * u[2];
  };
  d.jacobian_pattern = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {1, 2}, {2, 0}, {2, 1}, {2, 2}};
  d.jacobian_values = [p](double, const double* u, double* v) {
    v[0] = -p.sigma;
    v[1] = p.sigma;
    v[2] = p.rho - u[2];
    v[3] = -1.0;
    v[4] = -u[0];
    v[5] = u[1];
    v[6] = u[0];
    v[7] = -p.beta;
  };
  return {std::move(d), {1.0, 1.0, 1.0}};
}

ExampleSystem lorenz96(int size, double forcing) {
  if (size < 4) throw std::invalid_argument("lorenz96 size = " + std::to_string(size) + " must be >= 4");
  base::require_finite("lorenz96 forcing", forcing);
  const int n = size;
  const auto at = [n](int i) { return ((i % n) + n) % n; };
  DynamicalSystem d;
  d.name = "lorenz96";
  d.size = n;
  d.rhs = [n, forcing, at](double, const double* x, double* f) {
    for (int i = 0; i < n; ++i) f[i] = (x[at(i + 1)] - x[at(i - 2)]) * x[at(i - 1)] - x[i] + forcing;
  };
  // Per row i: columns i+1, i−2, i−1, i (distinct for N ≥ 4).
  for (int i = 0; i < n; ++i) {
    for (int col : {at(i + 1), at(i - 2), at(i - 1), i}) d.jacobian_pattern.emplace_back(i, col);
  }
  d.jacobian_values = [n, at](double, const double* x, double* v) {
    for (int i = 0; i < n; ++i) {
      v[4 * i + 0] = x[at(i - 1)];
      v[4 * i + 1] = -x[at(i - 1)];
      v[4 * i + 2] = x[at(i + 1)] - x[at(i - 2)];
      v[4 * i + 3] = -1.0;
    }
  };
  std::vector<double> start(static_cast<std::size_t>(n), forcing);
  start[0] += 0.01;
  return {std::move(d), std::move(start)};
}

}  // namespace rheochaos::analysis

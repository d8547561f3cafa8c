#include "rheochaos/analysis/dynamical_system.hpp"

#include <memory>
#include <stdexcept>

namespace rheochaos::analysis {

void DynamicalSystem::validate() const {
  const std::string who = "system '" + name + "'";
  if (size < 1) throw std::invalid_argument(who + ": size = " + std::to_string(size) + " must be >= 1");
  if (!rhs) throw std::invalid_argument(who + ": no right-hand side");
  if (!jacobian_values) throw std::invalid_argument(who + ": no Jacobian");
  for (const auto& [row, col] : jacobian_pattern) {
    if (row < 0 || col < 0 || row >= size || col >= size) {
      throw std::invalid_argument(who + ": Jacobian entry (" + std::to_string(row) + ", " + std::to_string(col) +
                                  ") is outside the " + std::to_string(size) + " x " + std::to_string(size) +
                                  " matrix");
    }
  }
}

void add_jacobian_product(std::span<const std::pair<int, int>> pattern, const double* values, const double* x,
                          double* y) {
  for (std::size_t k = 0; k < pattern.size(); ++k) y[pattern[k].first] += values[k] * x[pattern[k].second];
}

double jacobian_trace(std::span<const std::pair<int, int>> pattern, const double* values) {
  double trace = 0.0;
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    if (pattern[k].first == pattern[k].second) trace += values[k];
  }
  return trace;
}

DynamicalSystem model_dynamics(const pde::SemiDiscreteSystem& system) {
  auto model = std::make_shared<pde::SemiDiscreteSystem>(system);
  DynamicalSystem d;
  d.name = "model";
  d.size = model->size();
  d.jacobian_pattern = model->jacobian_pattern();
  d.rhs = [model](double t, const double* u, double* f) { model->rhs(t, u, f); };
  d.jacobian_values = [model](double t, const double* u, double* values) { model->jacobian_values(t, u, values); };
  return d;
}

}  // namespace rheochaos::analysis

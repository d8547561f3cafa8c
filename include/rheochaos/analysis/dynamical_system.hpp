#pragma once
// An autonomous or driven system u̇ = f(t, u) with its Jacobian ∂f/∂u given as values on a
// fixed sparsity pattern: everything a tangent-linear analysis (Lyapunov exponents) needs.
// The σ–w model (pde::SemiDiscreteSystem) and the validation systems (test_systems.hpp) are
// both of this form, so one Lyapunov code runs all of them.
//
// The callbacks may keep work buffers (the model does): one DynamicalSystem must not be used by
// two threads at once; build one per thread.
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rheochaos/pde/semi_discrete_system.hpp"

namespace rheochaos::analysis {

struct DynamicalSystem {
  std::string name;  // for messages and reports ("lorenz", "model", …)
  int size = 0;
  // f(t, u): pointers to size doubles.
  std::function<void(double t, const double* u, double* f)> rhs;
  // Structural nonzeros (row, col) of ∂f/∂u; jacobian_values fills one value per entry, in order.
  std::vector<std::pair<int, int>> jacobian_pattern;
  std::function<void(double t, const double* u, double* values)> jacobian_values;

  // Throws std::invalid_argument naming what is missing or out of range.
  void validate() const;
};

// y += J·x for J given as pattern values (x, y: size doubles).
void add_jacobian_product(std::span<const std::pair<int, int>> pattern, const double* values,
                          const double* x, double* y);
// tr J from pattern values (duplicate diagonal entries add up).
[[nodiscard]] double jacobian_trace(std::span<const std::pair<int, int>> pattern, const double* values);

// The semi-discrete σ–w model as a DynamicalSystem (holds its own copy of the system).
[[nodiscard]] DynamicalSystem model_dynamics(const pde::SemiDiscreteSystem& system);

}  // namespace rheochaos::analysis

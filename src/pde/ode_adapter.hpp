#pragma once
// Internal: the semi-discrete system as a client of the generic integrators (ode::Cvode on
// u̇ = f(u), ode::Ida on F(u, u̇) = 0), behind the small interface the run loop drives.
#include <memory>
#include <vector>

#include "rheochaos/pde/integrator.hpp"

namespace rheochaos::pde::detail {

enum class AdvanceStatus { reached, root_found };

class Solver {
 public:
  virtual ~Solver() = default;
  // Integrates to tout; on return t() and state() hold the reached point. Throws
  // IntegrationError on solver failure (with the last good state); exceptions of the system's
  // callbacks propagate unchanged.
  virtual AdvanceStatus advance(double tout) = 0;
  [[nodiscard]] virtual double t() const = 0;
  [[nodiscard]] virtual const std::vector<double>& state() const = 0;
  [[nodiscard]] virtual SolverStats stats() const = 0;
  // Index of the node whose stress crossed 0 after a root_found return (−1 if none).
  [[nodiscard]] virtual int root_node() const = 0;
};

// Throws std::invalid_argument naming the option and an alternative if the linear solver of
// run.solver cannot work with run's scheme and grid (part of Run::validate).
void validate_linear_solver(const Run& run);

// root_nodes: nodes whose σ is monitored for a downward zero crossing (empty: no root finding).
std::unique_ptr<Solver> make_solver(const SemiDiscreteSystem& system, const SolverSettings& settings,
                                    double t0, const std::vector<double>& u0,
                                    const std::vector<int>& root_nodes);

}  // namespace rheochaos::pde::detail

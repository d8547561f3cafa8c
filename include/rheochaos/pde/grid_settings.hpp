#pragma once
// The discretisation of a run: scheme, number of grid nodes and the length L of the domain
// y ∈ [0, L]. The grid itself (nodes, stencils, quadrature) is a Discretisation, made for a
// boundary condition by make_grid().
#include <memory>

#include "rheochaos/model/boundary_condition.hpp"
#include "rheochaos/pde/discretisation.hpp"

namespace rheochaos::pde {

struct GridSettings {
  // Default: the cheapest grid of bench/bench_pde_accuracy.cpp meeting 1e-4 relative accuracy
  // in the L = 10 limit cycle's period and orbit average and the lowest mode's growth rate, and
  // the L = 60 statistics within two standard errors, at rtol 1e-6 (notes/pde-benchmark.md,
  // 23 Dec 2026: fd4 with 100 points, 1.9× cheaper than the former fd2 with 200 points).
  Scheme scheme = Scheme::fd4;
  int points = 100;      // grid nodes (bounded: n = points − 1 intervals; periodic: n = points)
  double length = 10.0;  // L > 0

  // Throws std::invalid_argument naming the value: L ≤ 0 or not finite, fewer than 2 or more
  // than 10⁶ points. (A grid too coarse for the scheme is refused by make_grid.)
  void validate() const;
  // The grid for boundary condition `bc` (plate_mass: M of the plate condition). Validates,
  // and throws std::invalid_argument for a grid too coarse (or, spectral, too fine) for the scheme.
  [[nodiscard]] std::shared_ptr<const Discretisation> make_grid(model::BoundaryCondition bc,
                                                                double plate_mass = 1.0) const;
};

}  // namespace rheochaos::pde

#pragma once
// Internal: the tangent-linear (variational) equations of a DynamicalSystem as one ODE for
// ode::Cvode, the state augmented by K tangent vectors and the integral of tr J:
//
//   y = [u, v₁, …, v_K, q],   u̇ = f(t, u),   v̇ₖ = J(t, u) vₖ,   q̇ = tr J(t, u).
//
// The Newton iterations use the block-diagonal matrix diag(I − γJ, …, I − γJ, 1) (the coupling
// ∂(J v)/∂u is left out, as in CVODES' staggered sensitivity corrector): CVODE's direct band
// solver with a block size (ode_problem.hpp) factors one band LU of the state's size per setup,
// with the Jacobian CVODE saves and reuses, and applies it block by block. So K tangent vectors
// cost K extra triangular solves per Newton iteration, not a factorisation of an n(K+1) system,
// and no Krylov iteration.
#include <vector>

#include "rheochaos/analysis/dynamical_system.hpp"
#include "rheochaos/ode/band_lu.hpp"
#include "rheochaos/ode/matrix_view.hpp"
#include "rheochaos/ode/ode_problem.hpp"

namespace rheochaos::analysis::detail {

class TangentProblem {
 public:
  // system must outlive this object.
  TangentProblem(const DynamicalSystem& system, int vectors);

  [[nodiscard]] int state_size() const { return n_; }
  [[nodiscard]] int vectors() const { return k_; }
  [[nodiscard]] int size() const { return n_ * (k_ + 1) + 1; }
  [[nodiscard]] int trace_index() const { return n_ * (k_ + 1); }

  // The problem for ode::Cvode; its callbacks point into this object (keep it at a fixed address).
  [[nodiscard]] ode::OdeProblem problem();

 private:
  const DynamicalSystem* system_;
  int n_, k_;
  ode::BandOrdering ordering_;
  std::vector<double> rhs_values_, jacobian_values_;

  void rhs(double t, ode::ConstVector y, ode::MutableVector ydot);
  void jacobian(double t, ode::ConstVector y, ode::MatrixView J);
};

}  // namespace rheochaos::analysis::detail

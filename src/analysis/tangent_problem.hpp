#pragma once
// Internal: the tangent-linear (variational) equations of a DynamicalSystem as one ODE for
// ode::Cvode, the state augmented by K tangent vectors and the integral of tr J:
//
//   y = [u, v₁, …, v_K, q],   u̇ = f(t, u),   v̇ₖ = J(t, u) vₖ,   q̇ = tr J(t, u).
//
// The Newton iterations use the block-diagonal matrix diag(I − γJ, …, I − γJ, 1) (the coupling
// ∂(J v)/∂u is left out, as in CVODES' staggered sensitivity corrector) with the Jacobian saved
// at the last setup: GMRES on exactly that matrix, preconditioned by itself — factored once per
// setup as one band LU of the state's size and applied block by block — converges in one
// iteration. So K tangent vectors cost K extra triangular
// solves and J·v products per iteration, not a factorisation of an n(K+1) system.
#include <memory>
#include <optional>
#include <vector>

#include "rheochaos/analysis/dynamical_system.hpp"
#include "rheochaos/ode/band_lu.hpp"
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
  std::optional<ode::BandLu> newton_;
  std::vector<double> rhs_values_, newton_values_;

  void rhs(double t, ode::ConstVector y, ode::MutableVector ydot);
  void times_vector(ode::ConstVector v, ode::MutableVector jv) const;
  bool setup(double t, ode::ConstVector y, bool jacobian_ok, double gamma);
  void solve(ode::ConstVector r, ode::MutableVector z) const;
};

}  // namespace rheochaos::analysis::detail

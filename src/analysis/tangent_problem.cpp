#include "tangent_problem.hpp"

#include <algorithm>

#include "rheochaos/ode/errors.hpp"

namespace rheochaos::analysis::detail {

TangentProblem::TangentProblem(const DynamicalSystem& system, int vectors)
    : system_(&system), n_(system.size), k_(vectors) {
  system.validate();
  ordering_ = ode::reduce_bandwidth(n_, system.jacobian_pattern);
  newton_.emplace(n_, ordering_);
  const auto entries = system.jacobian_pattern.size();
  rhs_values_.resize(entries);
  newton_values_.resize(entries);
}

void TangentProblem::rhs(double t, ode::ConstVector y, ode::MutableVector ydot) {
  const auto& pattern = system_->jacobian_pattern;
  system_->rhs(t, y.data(), ydot.data());
  system_->jacobian_values(t, y.data(), rhs_values_.data());
  std::fill(ydot.begin() + n_, ydot.end(), 0.0);
  for (int k = 1; k <= k_; ++k) {
    add_jacobian_product(pattern, rhs_values_.data(), y.data() + k * n_, ydot.data() + k * n_);
  }
  ydot[trace_index()] = jacobian_trace(pattern, rhs_values_.data());
}

void TangentProblem::times_vector(ode::ConstVector v, ode::MutableVector jv) const {
  std::fill(jv.begin(), jv.end(), 0.0);
  for (int k = 0; k <= k_; ++k) {
    add_jacobian_product(system_->jacobian_pattern, newton_values_.data(), v.data() + k * n_, jv.data() + k * n_);
  }
}

bool TangentProblem::setup(double t, ode::ConstVector y, bool jacobian_ok, double gamma) {
  const auto& pattern = system_->jacobian_pattern;
  const bool fresh = !jacobian_ok;
  if (fresh) system_->jacobian_values(t, y.data(), newton_values_.data());
  newton_->set_zero();
  ode::MatrixView m = newton_->matrix();
  for (int i = 0; i < n_; ++i) m(i, i) = 1.0;
  for (std::size_t e = 0; e < pattern.size(); ++e) m(pattern[e].first, pattern[e].second) -= gamma * newton_values_[e];
  if (!newton_->factor()) throw ode::RecoverableError("singular Newton matrix of the tangent system");
  return fresh;
}

void TangentProblem::solve(ode::ConstVector r, ode::MutableVector z) const {
  std::copy(r.begin(), r.end(), z.begin());
  for (int k = 0; k <= k_; ++k) newton_->solve(z.subspan(static_cast<std::size_t>(k) * n_, n_));
}

ode::OdeProblem TangentProblem::problem() {
  ode::OdeProblem p;
  p.size = size();
  p.rhs = [this](double t, ode::ConstVector y, ode::MutableVector ydot) { rhs(t, y, ydot); };
  ode::OdeProblem::MatrixFreeJacobian mf;
  mf.times_vector = [this](double, ode::ConstVector, ode::ConstVector, ode::ConstVector v, ode::MutableVector jv) {
    times_vector(v, jv);
  };
  mf.preconditioner.setup = [this](double t, ode::ConstVector y, ode::ConstVector, bool jacobian_ok, double gamma) {
    return setup(t, y, jacobian_ok, gamma);
  };
  mf.preconditioner.solve = [this](double, ode::ConstVector, ode::ConstVector, ode::ConstVector r, ode::MutableVector z,
                                   double, double) { solve(r, z); };
  // J·v with the Jacobian saved at the last setup, as the preconditioner: the preconditioned
  // operator is the identity, GMRES ends after one iteration, and the Newton iteration is
  // CVODE's usual modified Newton with a lagged Jacobian.
  mf.krylov.max_dimension = 3;
  p.jacobian = std::move(mf);
  return p;
}

}  // namespace rheochaos::analysis::detail

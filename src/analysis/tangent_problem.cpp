#include "tangent_problem.hpp"

#include <algorithm>

namespace rheochaos::analysis::detail {

TangentProblem::TangentProblem(const DynamicalSystem& system, int vectors)
    : system_(&system), n_(system.size), k_(vectors) {
  system.validate();
  ordering_ = ode::reduce_bandwidth(n_, system.jacobian_pattern);
  const auto entries = system.jacobian_pattern.size();
  rhs_values_.resize(entries);
  jacobian_values_.resize(entries);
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

void TangentProblem::jacobian(double t, ode::ConstVector y, ode::MatrixView J) {
  const auto& pattern = system_->jacobian_pattern;
  system_->jacobian_values(t, y.data(), jacobian_values_.data());
  for (std::size_t e = 0; e < pattern.size(); ++e) J(pattern[e].first, pattern[e].second) += jacobian_values_[e];
}

ode::OdeProblem TangentProblem::problem() {
  ode::OdeProblem p;
  p.size = size();
  p.rhs = [this](double t, ode::ConstVector y, ode::MutableVector ydot) { rhs(t, y, ydot); };
  ode::OdeProblem::BandJacobian band(
      ordering_.lower, ordering_.upper,
      [this](double t, ode::ConstVector y, ode::ConstVector, ode::MatrixView J) { jacobian(t, y, J); },
      ordering_.position);
  band.block_size = n_;
  p.jacobian = std::move(band);
  return p;
}

}  // namespace rheochaos::analysis::detail

#include "rheochaos/fit/statistics_chi2.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rheochaos::fit {
namespace {

// Σ_b (u_b − ū)(v_b − v̄) / ((n − 1) n): the covariance of the two block averages.
double block_covariance(std::span<const double> u, std::span<const double> v) {
  const auto n = static_cast<double>(u.size());
  double mu = 0.0, mv = 0.0;
  for (std::size_t b = 0; b < u.size(); ++b) mu += u[b], mv += v[b];
  mu /= n, mv /= n;
  double sum = 0.0;
  for (std::size_t b = 0; b < u.size(); ++b) sum += (u[b] - mu) * (v[b] - mv);
  return sum / ((n - 1.0) * n);
}

}  // namespace

double statistics_chi2(std::span<const StatisticDifference> differences, bool correlated) {
  double independent = 0.0;
  for (const auto& d : differences) independent += d.pull * d.pull;
  if (!correlated) return independent;
  std::size_t count = 0;
  std::vector<const StatisticDifference*> blocked;
  double rest = 0.0;
  for (const auto& d : differences) {
    const std::size_t n = d.data_blocks.size();
    if (n >= 2 && d.model_blocks.size() == n && (count == 0 || n == count)) {
      count = n;
      blocked.push_back(&d);
    } else {
      rest += d.pull * d.pull;
    }
  }
  const auto p = static_cast<Eigen::Index>(blocked.size());
  if (p < 2) return independent;
  Eigen::MatrixXd covariance(p, p);
  for (Eigen::Index i = 0; i < p; ++i) {
    for (Eigen::Index j = 0; j < p; ++j) {
      const auto& a = *blocked[static_cast<std::size_t>(i)];
      const auto& b = *blocked[static_cast<std::size_t>(j)];
      covariance(i, j) = block_covariance(a.data_blocks, b.data_blocks) + block_covariance(a.model_blocks, b.model_blocks);
    }
  }
  Eigen::MatrixXd correlation = Eigen::MatrixXd::Identity(p, p);
  for (Eigen::Index i = 0; i < p; ++i) {
    for (Eigen::Index j = 0; j < p; ++j) {
      const double scale = std::sqrt(covariance(i, i) * covariance(j, j));
      if (i != j && scale > 0.0) correlation(i, j) = covariance(i, j) / scale;
    }
  }
  const Eigen::LDLT<Eigen::MatrixXd> factor(correlation);
  const Eigen::VectorXd pivots = factor.vectorD();
  if (factor.info() != Eigen::Success || !(pivots.minCoeff() > 1e-12 * pivots.maxCoeff())) return independent;
  Eigen::VectorXd z(p);
  for (Eigen::Index i = 0; i < p; ++i) z(i) = blocked[static_cast<std::size_t>(i)]->pull;
  const double nu = 2.0 * (static_cast<double>(count) - 1.0);
  const double unbiased = nu > static_cast<double>(p) + 1.0 ? (nu - static_cast<double>(p) - 1.0) / nu : 1.0;
  return z.dot(factor.solve(z)) * unbiased + rest;
}

}  // namespace rheochaos::fit

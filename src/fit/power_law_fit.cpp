#include "rheochaos/fit/power_law_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/model/critical_coefficients.hpp"

namespace rheochaos::fit {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

// a(φ) = exp(q) (φ_η − φ)^β for φ < φ_η, else 0, and its gradient in (q, φ_η, β).
double law(const std::array<double, 3>& theta, double phi, std::array<double, 3>* gradient) {
  const double gap = theta[1] - phi;
  if (!(gap > 0.0)) {
    if (gradient) *gradient = {0.0, 0.0, 0.0};
    return 0.0;
  }
  const double a = std::exp(theta[0] + theta[2] * std::log(gap));
  if (gradient) *gradient = {a, a * theta[2] / gap, a * std::log(gap)};
  return a;
}

struct Data {
  std::vector<double> phi, a;
  Matrix whitening;  // L⁻¹ with C = LLᵀ
};

double whitened_chi2(const Data& d, const std::array<double, 3>& theta) {
  Vector r(static_cast<Eigen::Index>(d.phi.size()));
  for (std::size_t i = 0; i < d.phi.size(); ++i) r[static_cast<Eigen::Index>(i)] = d.a[i] - law(theta, d.phi[i], nullptr);
  return (d.whitening * r).squaredNorm();
}

// Start: for trial φ_η above the largest φ with a > 0, ln a = q + β ln(φ_η − φ) is linear in
// (q, β); keep the trial with the smallest χ².
std::array<double, 3> start_values(const Data& d) {
  double phi_max = -1.0;
  for (std::size_t i = 0; i < d.phi.size(); ++i) {
    if (d.a[i] > 0) phi_max = std::max(phi_max, d.phi[i]);
  }
  std::array<double, 3> best{0.0, phi_max + 0.01, 1.0};
  double best_chi2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 200; ++k) {
    const double phi_eta = phi_max + 1e-5 * std::pow(1e4, k / 200.0);
    Matrix design(0, 2);
    Vector rhs(0);
    for (std::size_t i = 0; i < d.phi.size(); ++i) {
      if (!(d.a[i] > 0)) continue;
      design.conservativeResize(design.rows() + 1, 2);
      rhs.conservativeResize(rhs.size() + 1);
      design(design.rows() - 1, 0) = 1.0;
      design(design.rows() - 1, 1) = std::log(phi_eta - d.phi[i]);
      rhs[rhs.size() - 1] = std::log(d.a[i]);
    }
    const Vector qb = design.colPivHouseholderQr().solve(rhs);
    const std::array<double, 3> theta{qb[0], phi_eta, std::max(qb[1], 0.0)};
    const double chi2 = whitened_chi2(d, theta);
    if (std::isfinite(chi2) && chi2 < best_chi2) {
      best_chi2 = chi2;
      best = theta;
    }
  }
  return best;
}

Estimate propagate(double value, const Vector& gradient, const Matrix& covariance) {
  return Estimate{value, std::sqrt(gradient.dot(covariance * gradient)), false};
}

}  // namespace

double PowerLawFit::a(double phi) const {
  return law({std::log(amplitude.value), phi_eta.value, beta.value}, phi, nullptr);
}

PowerLawFit fit_power_law(const FlowCurveFit& flow, const LeastSquaresSettings& settings) {
  const std::size_t n = flow.a.size(), p_flow = flow.parameter_names.size();
  if (n < 3) {
    throw std::invalid_argument("power-law fit of a(phi): " + std::to_string(n) +
                                " packing fractions for 3 parameters (K, phi_eta, beta): need at least 3");
  }
  Data d;
  std::size_t positive = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(flow.phi[i])) {
      throw std::invalid_argument("power-law fit of a(phi): phi of " + flow.sources[i] + " is not known");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (flow.phi[j] == flow.phi[i]) {
        throw std::invalid_argument("power-law fit of a(phi): phi = " + base::format_value(flow.phi[i]) +
                                    " appears twice (" + flow.sources[j] + ", " + flow.sources[i] + ")");
      }
    }
    d.phi.push_back(flow.phi[i]);
    d.a.push_back(flow.a[i].value);
    if (flow.a[i].value > 0) ++positive;
  }
  if (positive < 2) throw std::invalid_argument("power-law fit of a(phi): fewer than two packings with a > 0");
  Matrix covariance_a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) covariance_a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = flow.covariance[i * p_flow + j];
  }
  const Eigen::LLT<Matrix> cholesky(covariance_a);
  if (cholesky.info() != Eigen::Success || !covariance_a.allFinite()) {
    throw std::invalid_argument("power-law fit of a(phi): the covariance of the a values is not positive definite");
  }
  d.whitening = cholesky.matrixL().solve(Matrix::Identity(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n)));

  LeastSquaresProblem problem;
  problem.parameter_names = {"ln K", "phi_eta", "beta"};
  problem.residuals = n;
  problem.lower_bounds = {unbounded, unbounded, 0.0};
  problem.residual = [&d](std::span<const double> x, std::span<double> f) {
    Vector r(static_cast<Eigen::Index>(d.phi.size()));
    for (std::size_t i = 0; i < d.phi.size(); ++i) r[static_cast<Eigen::Index>(i)] = d.a[i] - law({x[0], x[1], x[2]}, d.phi[i], nullptr);
    const Vector w = d.whitening * r;
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = w[static_cast<Eigen::Index>(i)];
  };
  problem.jacobian = [&d](std::span<const double> x, JacobianView jacobian) {
    Matrix m(static_cast<Eigen::Index>(d.phi.size()), 3);
    for (std::size_t i = 0; i < d.phi.size(); ++i) {
      std::array<double, 3> g{};
      (void)law({x[0], x[1], x[2]}, d.phi[i], &g);
      for (std::size_t k = 0; k < 3; ++k) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = -g[k];
    }
    const Matrix jw = d.whitening * m;
    for (std::size_t i = 0; i < jacobian.rows(); ++i) {
      for (std::size_t k = 0; k < 3; ++k) jacobian(i, k) = jw(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k));
    }
  };
  const auto start = start_values(d);
  const LeastSquaresResult solution = solve_least_squares(problem, {start[0], start[1], start[2]}, settings);
  if (!solution.undetermined.empty()) {
    throw std::invalid_argument("power-law fit of a(phi): the a values do not determine " + solution.undetermined);
  }

  PowerLawFit fit;
  fit.covariance = solution.covariance;
  fit.residuals = solution.residuals;
  fit.chi2 = solution.chi2;
  fit.dof = solution.dof;
  fit.chi2_dof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : nan;
  fit.converged = solution.converged;
  fit.why = solution.why;
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> law_covariance(solution.covariance.data());
  const double q = solution.x[0], phi_eta = solution.x[1], beta = solution.x[2];
  const double K = std::exp(q);
  fit.amplitude = Estimate{K, K * std::sqrt(law_covariance(0, 0)), false};
  fit.phi_eta = Estimate{phi_eta, std::sqrt(law_covariance(1, 1)), solution.at_bound[1]};
  fit.beta = Estimate{beta, std::sqrt(law_covariance(2, 2)), solution.at_bound[2]};

  // Joint covariance of (q, φ_η, β, b, c): θ̂ responds to the a's as dθ/da = −Σθ Jᵀ L⁻¹, which
  // carries the a's covariance with (b, c) over to the law.
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>> jacobian(
      solution.jacobian.data(), static_cast<Eigen::Index>(n), 3);
  const Matrix sensitivity = -law_covariance * jacobian.transpose() * d.whitening;  // 3 × n
  Matrix cross(static_cast<Eigen::Index>(n), 2), covariance_bc(2, 2);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 2; ++k) cross(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = flow.covariance[i * p_flow + n + k];
  }
  for (std::size_t j = 0; j < 2; ++j) {
    for (std::size_t k = 0; k < 2; ++k) covariance_bc(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) = flow.covariance[(n + j) * p_flow + n + k];
  }
  Matrix joint(5, 5);
  joint.topLeftCorner(3, 3) = law_covariance;
  joint.topRightCorner(3, 2) = sensitivity * cross;
  joint.bottomLeftCorner(2, 3) = joint.topRightCorner(3, 2).transpose();
  joint.bottomRightCorner(2, 2) = covariance_bc;

  const double b = flow.b.value, c = flow.c.value;
  const double phi_min = *std::min_element(d.phi.begin(), d.phi.end());
  const double phi_max = *std::max_element(d.phi.begin(), d.phi.end());
  if (b > 0 && c > 0) {
    const double a_c = model::critical_a(b, c);
    fit.a_c = propagate(a_c, (Vector(2) << 1.5 * a_c / b, -0.5 * a_c / c).finished(), covariance_bc);
    const auto packing = [&](double level, const char* name) {
      const double u = std::exp((std::log(level) - q) / beta);
      Vector gradient(5);
      gradient << u / beta, 1.0, u * (std::log(level) - q) / (beta * beta), -u / beta * 1.5 / b, u / beta * 0.5 / c;
      const Estimate e = propagate(phi_eta - u, gradient, joint);
      if (e.value < phi_min || e.value > phi_max) {
        fit.warnings.push_back(std::string(name) + " = " + base::format_value(e.value) +
                               " lies outside the fitted phi range [" + base::format_value(phi_min) + ", " +
                               base::format_value(phi_max) + "]: extrapolated by the power law");
      }
      return e;
    };
    fit.phi_c = packing(a_c, "phi_c");
    fit.phi_sigma = packing(a_c * model::yield_to_critical_ratio(), "phi_sigma");
  } else {
    fit.a_c = fit.phi_c = fit.phi_sigma = Estimate{nan, nan, false};
    fit.warnings.push_back("b or c is 0: no critical point, so phi_c and phi_sigma do not exist");
  }
  if (fit.beta.at_bound) fit.warnings.push_back("beta ran to its bound 0");
  if (!fit.converged) fit.warnings.push_back("the a(phi) fit did not converge: " + fit.why);
  if (fit.dof > 0 && fit.chi2_dof > 1.0 + 3.0 * std::sqrt(2.0 / static_cast<double>(fit.dof))) {
    fit.warnings.push_back("a(phi) fit: chi2/dof = " + base::format_value(fit.chi2_dof) +
                           ": the power law does not describe the fitted a within their errors");
  }
  return fit;
}

}  // namespace rheochaos::fit

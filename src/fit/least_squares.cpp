#include "rheochaos/fit/least_squares.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gsl_multifit.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::fit {
namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void check_problem(const LeastSquaresProblem& problem, const std::vector<double>& start) {
  const std::size_t p = problem.parameter_names.size();
  if (p == 0) throw std::invalid_argument("least squares: no parameters");
  if (problem.penalties > problem.residuals || problem.residuals - problem.penalties < p) {
    throw std::invalid_argument("least squares: " + std::to_string(problem.residuals - std::min(problem.penalties, problem.residuals)) + " data for " +
                                std::to_string(p) + " parameters (need at least as many data as parameters)");
  }
  if (start.size() != p) throw std::invalid_argument("least squares: start has the wrong size");
  if (!problem.lower_bounds.empty() && problem.lower_bounds.size() != p) {
    throw std::invalid_argument("least squares: lower bounds have the wrong size");
  }
  if (!problem.residual || !problem.jacobian) throw std::invalid_argument("least squares: residual or Jacobian missing");
  for (std::size_t j = 0; j < p; ++j) {
    base::require_finite("start value of " + problem.parameter_names[j], start[j]);
    if (!problem.lower_bounds.empty() && start[j] < problem.lower_bounds[j]) {
      throw std::invalid_argument("least squares: start " + problem.parameter_names[j] + " = " +
                                  base::format_value(start[j]) + " is below its bound " +
                                  base::format_value(problem.lower_bounds[j]));
    }
  }
}

// The full problem seen through the free parameters only; the others stay at their values in x.
struct Reduced {
  const LeastSquaresProblem& full;
  std::vector<std::size_t> free;
  mutable std::vector<double> x;         // full parameter vector
  mutable std::vector<double> jacobian;  // full n × p

  void expand(std::span<const double> x_free) const {
    for (std::size_t k = 0; k < free.size(); ++k) x[free[k]] = x_free[k];
  }
  [[nodiscard]] detail::UnconstrainedProblem problem() const {
    detail::UnconstrainedProblem u;
    u.residuals = full.residuals;
    u.parameters = free.size();
    u.residual = [this](std::span<const double> x_free, std::span<double> f) {
      expand(x_free);
      full.residual(x, f);
    };
    u.jacobian = [this](std::span<const double> x_free, JacobianView reduced) {
      expand(x_free);
      const std::size_t p = x.size();
      jacobian.assign(full.residuals * p, 0.0);
      full.jacobian(x, JacobianView(jacobian.data(), full.residuals, p));
      for (std::size_t i = 0; i < full.residuals; ++i) {
        for (std::size_t k = 0; k < free.size(); ++k) reduced(i, k) = jacobian[i * p + free[k]];
      }
    };
    return u;
  }
};

// Covariance (JᵀJ)⁻¹ through the SVD of the column-scaled Jacobian of the data (penalties
// excluded); names the parameter of a singular direction instead when J is rank deficient.
void covariance_of(LeastSquaresResult& result, const LeastSquaresProblem& problem, double threshold) {
  const std::size_t n = problem.residuals - problem.penalties, p = problem.parameter_names.size();
  const Eigen::Map<const Matrix> jacobian(result.jacobian.data(), static_cast<Eigen::Index>(n),
                                          static_cast<Eigen::Index>(p));
  Eigen::VectorXd scale = jacobian.colwise().norm().transpose();
  result.covariance.assign(p * p, std::nan(""));
  for (std::size_t j = 0; j < p; ++j) {
    if (!(scale[static_cast<Eigen::Index>(j)] > 0.0)) {
      result.undetermined = problem.parameter_names[j];
      return;
    }
  }
  const Matrix scaled = jacobian * scale.cwiseInverse().asDiagonal();
  const Eigen::JacobiSVD<Matrix> svd(scaled, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const Eigen::Index last = s.size() - 1;
  if (!(s[last] > threshold * s[0])) {
    Eigen::Index dominant = 0;
    svd.matrixV().col(last).cwiseAbs().maxCoeff(&dominant);
    result.undetermined = problem.parameter_names[static_cast<std::size_t>(dominant)];
    return;
  }
  const Matrix v_over_s = svd.matrixV() * s.cwiseInverse().asDiagonal();
  const Matrix scaled_covariance = v_over_s * v_over_s.transpose();
  const Matrix covariance =
      scale.cwiseInverse().asDiagonal() * scaled_covariance * scale.cwiseInverse().asDiagonal();
  Eigen::Map<Matrix>(result.covariance.data(), static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p)) =
      covariance;
}

}  // namespace

LeastSquaresResult solve_least_squares(const LeastSquaresProblem& problem, std::vector<double> start,
                                       const LeastSquaresSettings& settings) {
  check_problem(problem, start);
  const std::size_t n = problem.residuals, p = problem.parameter_names.size();
  std::vector<double> lower = problem.lower_bounds;
  if (lower.empty()) lower.assign(p, unbounded);
  const std::size_t max_changes = settings.max_active_set_changes > 0 ? settings.max_active_set_changes : 4 * p + 4;

  LeastSquaresResult result;
  result.x = std::move(start);
  result.at_bound.assign(p, false);
  std::vector<double> f(n), jacobian(n * p);
  detail::SolveOutcome last{true, "all parameters at their bounds", 0};
  std::size_t changes = 0;
  bool settled = false;
  while (changes <= max_changes) {
    Reduced reduced{problem, {}, result.x, {}};
    for (std::size_t j = 0; j < p; ++j) {
      if (!result.at_bound[j]) reduced.free.push_back(j);
    }
    if (!reduced.free.empty()) {
      std::vector<double> trial(reduced.free.size());
      for (std::size_t k = 0; k < trial.size(); ++k) trial[k] = result.x[reduced.free[k]];
      detail::GslMultifit solver(n, trial.size());
      last = solver.solve(reduced.problem(), trial, settings);
      result.iterations += last.iterations;
      // Cut a step that leaves the feasible region back to the first bound it crosses.
      double step = 1.0;
      for (std::size_t k = 0; k < trial.size(); ++k) {
        const std::size_t j = reduced.free[k];
        if (trial[k] < lower[j]) step = std::min(step, (result.x[j] - lower[j]) / (result.x[j] - trial[k]));
      }
      if (step < 1.0) {
        for (std::size_t k = 0; k < trial.size(); ++k) {
          const std::size_t j = reduced.free[k];
          const double cut = result.x[j] + step * (trial[k] - result.x[j]);
          if (trial[k] < lower[j] && cut <= lower[j] + 1e-14 * std::max(1.0, std::fabs(lower[j]))) {
            result.x[j] = lower[j];
            result.at_bound[j] = true;
          } else {
            result.x[j] = std::max(cut, lower[j]);
          }
        }
        ++changes;
        continue;
      }
      for (std::size_t k = 0; k < trial.size(); ++k) result.x[reduced.free[k]] = trial[k];
    }
    // Release the bound whose multiplier has the wrong sign by the largest predicted gain.
    problem.residual(result.x, f);
    problem.jacobian(result.x, JacobianView(jacobian.data(), n, p));
    double chi2 = 0.0;
    for (double r : f) chi2 += r * r;
    std::size_t release = p;
    double best_gain = 1e-10 * std::max(chi2, 1.0);
    for (std::size_t j = 0; j < p; ++j) {
      if (!result.at_bound[j]) continue;
      double half_gradient = 0.0, curvature = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        half_gradient += f[i] * jacobian[i * p + j];
        curvature += jacobian[i * p + j] * jacobian[i * p + j];
      }
      if (half_gradient < 0.0 && curvature > 0.0 && half_gradient * half_gradient / curvature > best_gain) {
        best_gain = half_gradient * half_gradient / curvature;
        release = j;
      }
    }
    if (release == p) {
      settled = true;
      break;
    }
    result.at_bound[release] = false;
    ++changes;
  }

  problem.residual(result.x, f);
  problem.jacobian(result.x, JacobianView(jacobian.data(), n, p));
  result.residuals = f;
  result.jacobian = jacobian;
  const std::size_t data = n - problem.penalties;
  result.chi2 = 0.0;
  for (std::size_t i = 0; i < data; ++i) result.chi2 += f[i] * f[i];
  result.dof = data - p;
  result.converged = last.converged && settled;
  result.why = settled ? last.why : "the active set of bounds did not settle after " + std::to_string(changes) + " changes";
  covariance_of(result, problem, settings.degeneracy_threshold);
  return result;
}

}  // namespace rheochaos::fit

// Bounded nonlinear least squares: exact recovery, the active set against a closed-form
// constrained solution, degenerate Jacobians named, bad problems refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rheochaos/fit/least_squares.hpp"

using namespace rheochaos::fit;

namespace {

// y = A exp(−k t) + C on t = 0 … 4: a nonlinear model.
LeastSquaresProblem exponential_decay(std::vector<double> t, std::vector<double> y) {
  LeastSquaresProblem problem;
  problem.parameter_names = {"A", "k", "C"};
  problem.residuals = t.size();
  problem.residual = [t, y](std::span<const double> x, std::span<double> f) {
    for (std::size_t i = 0; i < t.size(); ++i) f[i] = x[0] * std::exp(-x[1] * t[i]) + x[2] - y[i];
  };
  problem.jacobian = [t](std::span<const double> x, JacobianView jacobian) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double e = std::exp(-x[1] * t[i]);
      jacobian(i, 0) = e;
      jacobian(i, 1) = -x[0] * t[i] * e;
      jacobian(i, 2) = 1.0;
    }
  };
  return problem;
}

// y = x₀ + x₁ t, linear, with x ≥ 0.
LeastSquaresProblem straight_line(std::vector<double> t, std::vector<double> y) {
  LeastSquaresProblem problem;
  problem.parameter_names = {"intercept", "slope"};
  problem.residuals = t.size();
  problem.lower_bounds = {0.0, 0.0};
  problem.residual = [t, y](std::span<const double> x, std::span<double> f) {
    for (std::size_t i = 0; i < t.size(); ++i) f[i] = x[0] + x[1] * t[i] - y[i];
  };
  problem.jacobian = [t](std::span<const double>, JacobianView jacobian) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      jacobian(i, 0) = 1.0;
      jacobian(i, 1) = t[i];
    }
  };
  return problem;
}

}  // namespace

TEST(LeastSquares, RecoversANonlinearModelFromExactData) {
  std::vector<double> t, y;
  for (int i = 0; i <= 40; ++i) {
    t.push_back(0.1 * i);
    y.push_back(2.5 * std::exp(-1.3 * t.back()) + 0.4);
  }
  const auto result = solve_least_squares(exponential_decay(t, y), {1.0, 0.5, 0.0});
  ASSERT_TRUE(result.converged) << result.why;
  EXPECT_NEAR(result.x[0], 2.5, 1e-9);
  EXPECT_NEAR(result.x[1], 1.3, 1e-9);
  EXPECT_NEAR(result.x[2], 0.4, 1e-9);
  EXPECT_LT(result.chi2, 1e-18);
  EXPECT_EQ(result.dof, t.size() - 3);
}

TEST(LeastSquares, CovarianceOfALinearModelIsTheInverseNormalMatrix) {
  // For y = x₀ + x₁ t, (JᵀJ)⁻¹ = [[Σt², −Σt], [−Σt, n]] / (nΣt² − (Σt)²).
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0, 4.0}, y{1.0, 3.1, 4.9, 7.2, 8.8};
  const auto result = solve_least_squares(straight_line(t, y), {1.0, 1.0});
  double st = 0, stt = 0;
  for (double v : t) st += v, stt += v * v;
  const double det = 5 * stt - st * st;
  EXPECT_NEAR(result.covariance[0], stt / det, 1e-12);
  EXPECT_NEAR(result.covariance[1], -st / det, 1e-12);
  EXPECT_NEAR(result.covariance[3], 5 / det, 1e-12);
  EXPECT_FALSE(result.at_bound[0] || result.at_bound[1]);
}

TEST(LeastSquares, ActiveSetFindsTheConstrainedMinimum) {
  // Falling data: the unconstrained slope is negative; with slope ≥ 0 the minimum is slope = 0,
  // intercept = mean(y), where ∂χ²/∂slope > 0 (the bound holds the fit back).
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0}, y{4.0, 3.0, 2.5, 1.5};
  const auto result = solve_least_squares(straight_line(t, y), {1.0, 1.0});
  ASSERT_TRUE(result.converged) << result.why;
  EXPECT_TRUE(result.at_bound[1]);
  EXPECT_FALSE(result.at_bound[0]);
  EXPECT_EQ(result.x[1], 0.0);
  EXPECT_NEAR(result.x[0], 11.0 / 4.0, 1e-9);  // xtol = 1e-10 relative
  double half_gradient = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) half_gradient += result.residuals[i] * t[i];
  EXPECT_GT(half_gradient, 0.0);
}

TEST(LeastSquares, ReleasesABoundThatShouldNotHold) {
  // Starting on the bound of a parameter whose optimum is inside: the multiplier has the wrong
  // sign and the bound is released.
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0}, y{1.0, 3.0, 5.0, 7.0};
  auto problem = straight_line(t, y);
  const auto result = solve_least_squares(problem, {0.0, 0.0});
  ASSERT_TRUE(result.converged) << result.why;
  EXPECT_NEAR(result.x[0], 1.0, 1e-10);
  EXPECT_NEAR(result.x[1], 2.0, 1e-10);
  EXPECT_FALSE(result.at_bound[0] || result.at_bound[1]);
}

TEST(LeastSquares, NamesTheParameterOfADegenerateDirection) {
  // All data at t = 0: the slope's column of the Jacobian vanishes.
  LeastSquaresProblem problem = straight_line({0.0, 0.0, 0.0}, {1.0, 1.1, 0.9});
  const auto result = solve_least_squares(problem, {1.0, 1.0});
  EXPECT_EQ(result.undetermined, "slope");
  EXPECT_TRUE(std::isnan(result.covariance[0]));
}

TEST(LeastSquares, RefusesIllPosedProblems) {
  EXPECT_THROW((void)solve_least_squares(straight_line({1.0}, {1.0}), {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW((void)solve_least_squares(straight_line({1.0, 2.0}, {1.0, 2.0}), {-1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW((void)solve_least_squares(straight_line({1.0, 2.0}, {1.0, 2.0}), {std::nan(""), 1.0}),
               std::invalid_argument);
  EXPECT_THROW((void)solve_least_squares(straight_line({1.0, 2.0}, {1.0, 2.0}), {1.0}), std::invalid_argument);
}

TEST(LeastSquares, ANonFiniteResidualStopsTheSolverAndSaysSo) {
  auto problem = straight_line({0.0, 1.0, 2.0}, {1.0, std::nan(""), 2.0});
  const auto result = solve_least_squares(problem, {1.0, 1.0});
  EXPECT_FALSE(result.converged);
  EXPECT_NE(result.why.find("not finite"), std::string::npos) << result.why;
}

TEST(LeastSquares, ExceptionsOfTheCallbacksReachTheCaller) {
  auto problem = straight_line({0.0, 1.0, 2.0}, {1.0, 2.0, 3.0});
  problem.residual = [](std::span<const double>, std::span<double>) { throw std::domain_error("outside the model"); };
  EXPECT_THROW((void)solve_least_squares(problem, {1.0, 1.0}), std::domain_error);
}

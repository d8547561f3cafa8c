// Errors for serially correlated residuals (AR(1) noise): the variance factor against the
// exact one of an AR(1) process, the cases where correlation cannot matter, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "rheochaos/fit/serial_correlation.hpp"

using namespace rheochaos::fit;

namespace {

std::vector<double> ar1(double rho, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<double> x(n);
  x[0] = normal(rng);
  for (std::size_t i = 1; i < n; ++i) x[i] = rho * x[i - 1] + std::sqrt(1 - rho * rho) * normal(rng);
  return x;
}

}  // namespace

TEST(SerialCorrelation, AMeanOfAR1NoiseHasTheIntegratedCorrelationTimeAsItsVarianceFactor) {
  // A constant Jacobian (the fit of a mean): Var = (1/n²) Σᵢⱼ ρ^|i−j| → (1 + ρ)/((1 − ρ) n).
  constexpr std::size_t n = 20000;
  const std::vector<double> ones(n, 1.0);
  for (const double rho : {0.0, 0.6, 0.9}) {
    const auto s = ar1_serial_correlation(ones, ar1(rho, n, 11));
    EXPECT_NEAR(s.lag1, rho, 0.02) << rho;
    const double exact = (1 + rho) / (1 - rho);
    EXPECT_NEAR(s.correlation_samples, exact, 0.1 * exact) << rho;
    EXPECT_NEAR(s.variance_ratio, exact, 0.1 * exact) << rho;
  }
}

TEST(SerialCorrelation, OnePointsParameterIsNotAffectedByTheCorrelation) {
  // A Jacobian with one non-zero entry: the other points carry no information about x, so
  // how they correlate with it does not change its variance.
  constexpr std::size_t n = 500;
  std::vector<double> jacobian(n, 0.0);
  jacobian[250] = 3.0;
  const auto s = ar1_serial_correlation(jacobian, ar1(0.8, n, 5));
  EXPECT_GT(s.lag1, 0.7);
  EXPECT_DOUBLE_EQ(s.variance_ratio, 1.0);
}

TEST(SerialCorrelation, AlternatingJacobianCancelsPositivelyCorrelatedNoise) {
  // J = (−1)^i against positively correlated noise: neighbouring errors cancel in Jᵀf, so the
  // variance is below the independent one — the factor is Σ(−ρ)^|l| = (1 − ρ)/(1 + ρ).
  constexpr std::size_t n = 20000;
  std::vector<double> jacobian(n);
  for (std::size_t i = 0; i < n; ++i) jacobian[i] = i % 2 == 0 ? 1.0 : -1.0;
  const auto s = ar1_serial_correlation(jacobian, ar1(0.6, n, 3));
  EXPECT_NEAR(s.variance_ratio, 0.4 / 1.6, 0.05);
}

TEST(SerialCorrelation, RefusesBadInput) {
  const std::vector<double> three{1.0, 2.0, 3.0}, two{1.0, 2.0}, zeros{0.0, 0.0, 0.0};
  EXPECT_THROW((void)ar1_serial_correlation(three, two), std::invalid_argument);
  EXPECT_THROW((void)ar1_serial_correlation(two, two), std::invalid_argument);
  try {
    (void)ar1_serial_correlation(zeros, three);
    FAIL() << "a zero Jacobian was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Jacobian is zero"), std::string::npos) << e.what();
  }
}

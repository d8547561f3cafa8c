// Lyapunov exponents of the validation systems: exact invariants (Σλ = tr J for constant-trace
// systems), published values, and two routes to the same exponent.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/test_systems.hpp"

namespace {

using namespace rheochaos;

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

analysis::LyapunovSettings fixed_time(int exponents, double transient, double time) {
  analysis::LyapunovSettings s;
  s.exponents = exponents;
  s.transient = transient;
  s.max_time = time;
  s.relative_tolerance = 0;
  s.absolute_tolerance = 0;
  s.integrator.rtol = 1e-6;
  s.integrator.atol = 1e-8;
  return s;
}

// Published: λ = (0.9056, 0, −14.5723) (Sprott, "Chaos and Time-Series Analysis", 2003; Viswanath
// 1998 for λ₁); Σλ = −(σ + 1 + β) = −41/3 exactly, since tr J is constant.
TEST(LyapunovLorenz, SpectrumMatchesPublishedValuesAndTraceExactly) {
  const auto lorenz = analysis::lorenz();
  const auto r = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, fixed_time(3, 50, 1000));
  ASSERT_EQ(r.lambda.size(), 3U);
  const double published[3] = {0.9056, 0.0, -14.5723};
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::isfinite(r.lambda_err[i])) << i;
    EXPECT_LT(r.lambda_err[i], 0.02) << i;
    EXPECT_NEAR(r.lambda[i], published[i], 4 * r.lambda_err[i]) << i;
  }
  EXPECT_NEAR(r.trace_average, -41.0 / 3.0, 1e-9);
  EXPECT_GE(r.t_average, 1000.0);
  EXPECT_LT(r.t_average, 1000.0 + r.qr_interval);
  // D = 2 + (λ₁ + λ₂)/|λ₃| ≈ 2.062.
  ASSERT_TRUE(r.kaplan_yorke.has_value());
  EXPECT_NEAR(*r.kaplan_yorke, 2.0 + (r.lambda[0] + r.lambda[1]) / std::abs(r.lambda[2]), 1e-12);
  EXPECT_NEAR(*r.kaplan_yorke, 2.0 + 0.9056 / 14.5723, 0.005);
}

// Liouville: Σ log R_ii over the window is log det of the tangent flow, = ∫ tr J dt, at any
// averaging time; the difference is integration error and falls with the tolerance.
TEST(LyapunovLorenz, SpectrumSumConvergesToTraceWithTolerance) {
  const auto lorenz = analysis::lorenz();
  double previous = 0;
  for (const double rtol : {1e-5, 1e-7, 1e-9}) {
    auto s = fixed_time(3, 10, 50);
    s.integrator.rtol = rtol;
    s.integrator.atol = rtol * 1e-2;
    const auto r = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, s);
    const double error = std::abs(sum(r.lambda) + 41.0 / 3.0);
    if (rtol < 1e-5) {
      EXPECT_LT(error, previous / 10) << "rtol " << rtol;
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-6);
}

// N = 40, F = 8: tr J = −40 everywhere, so the full spectrum sums to −40 exactly.
TEST(LyapunovLorenz96, FullSpectrumSumsToTrace) {
  const auto l96 = analysis::lorenz96(40, 8.0);
  const auto r = analysis::lyapunov_spectrum(l96.system, 0.0, l96.initial_state, fixed_time(40, 20, 20));
  ASSERT_EQ(r.lambda.size(), 40U);
  EXPECT_NEAR(r.trace_average, -40.0, 1e-9);
  EXPECT_NEAR(sum(r.lambda), -40.0, 1e-4);
  EXPECT_TRUE(std::is_sorted(r.lambda.rbegin(), r.lambda.rend())) << "largest first";
  EXPECT_GT(r.lambda.front(), 0.0);
}

// λ₁ from one tangent vector equals λ₁ of the full spectrum (within their errors).
TEST(LyapunovLorenz96, LargestExponentAloneAgreesWithFullSpectrum) {
  const auto l96 = analysis::lorenz96(40, 8.0);
  const auto one = analysis::lyapunov_spectrum(l96.system, 0.0, l96.initial_state, fixed_time(1, 20, 200));
  const auto all = analysis::lyapunov_spectrum(l96.system, 0.0, l96.initial_state, fixed_time(4, 20, 200));
  ASSERT_TRUE(std::isfinite(one.lambda_err[0]) && std::isfinite(all.lambda_err[0]));
  EXPECT_LT(one.lambda_err[0], 0.1);
  EXPECT_NEAR(one.lambda[0], all.lambda[0], 3 * std::hypot(one.lambda_err[0], all.lambda_err[0]));
}

}  // namespace

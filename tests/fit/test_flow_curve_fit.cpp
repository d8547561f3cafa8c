// The flow-curve fit: known coefficients recovered from synthetic data, the reported errors
// right (pulls over many seeds), bounds that hold, and bad data refused with a message.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <stdexcept>

#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/model/critical_coefficients.hpp"
#include "rheochaos/model/flow_curve.hpp"

using namespace rheochaos::fit;
using rheochaos::model::FlowCurve;

namespace {

std::vector<double> log_spaced(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo * std::pow(hi / lo, i / (n - 1.0)));
  return v;
}

// Points of `truth` at log-spaced σ with relative rate errors and (optionally) stress errors;
// noise from `seed` (none for seed 0).
FlowCurveData synthetic(const FlowCurve& truth, unsigned seed, double rate_error, double stress_error, double phi = 0.8,
                        int n = 20) {
  FlowCurveData d;
  d.phi = phi;
  d.source = "synthetic phi " + std::to_string(phi);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  for (double sigma : log_spaced(0.02, 2.0, n)) {
    const double e_sigma = stress_error * sigma;
    const double e_gdot = rate_error * (std::fabs(truth.strain_rate(sigma)) + 1e-3);
    const double measured_sigma = seed == 0 ? sigma : sigma + e_sigma * normal(rng);
    const double measured_gdot = truth.strain_rate(sigma) + (seed == 0 ? 0.0 : e_gdot * normal(rng));
    d.sigma.push_back(measured_sigma);
    d.gdot.push_back(measured_gdot);
    if (rate_error > 0) d.gdot_err.push_back(e_gdot);
    if (stress_error > 0) d.sigma_err.push_back(e_sigma);
  }
  return d;
}

struct PullStatistics {
  double mean = 0.0, width = 0.0, inside_one_sigma = 0.0;
};

PullStatistics statistics(const std::vector<double>& pulls) {
  PullStatistics s;
  for (double p : pulls) s.mean += p;
  s.mean /= static_cast<double>(pulls.size());
  for (double p : pulls) {
    s.width += (p - s.mean) * (p - s.mean);
    s.inside_one_sigma += std::fabs(p) < 1.0 ? 1.0 : 0.0;
  }
  s.width = std::sqrt(s.width / static_cast<double>(pulls.size() - 1));
  s.inside_one_sigma /= static_cast<double>(pulls.size());
  return s;
}

// Over `seeds` noisy copies of the same curve: the pulls (fit − truth)/error of a, b, c.
void expect_honest_errors(const FlowCurve& truth, double rate_error, double stress_error) {
  constexpr int seeds = 200;
  std::vector<double> pulls[3];
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const auto fit = fit_flow_curves({synthetic(truth, seed, rate_error, stress_error)});
    ASSERT_TRUE(fit.converged) << seed << ": " << fit.why;
    ASSERT_FALSE(fit.a[0].at_bound || fit.b.at_bound || fit.c.at_bound) << seed;
    pulls[0].push_back((fit.a[0].value - truth.a) / fit.a[0].error);
    pulls[1].push_back((fit.b.value - truth.b) / fit.b.error);
    pulls[2].push_back((fit.c.value - truth.c) / fit.c.error);
  }
  const char* names[3] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    const auto s = statistics(pulls[k]);
    // Width 1 ± 0.15 (the criterion; its sampling error at 200 seeds is 0.05); mean
    // within 3/√200 of 0; 68 % inside one error (binomial 3σ: ± 0.10).
    EXPECT_NEAR(s.width, 1.0, 0.15) << names[k];
    EXPECT_NEAR(s.mean, 0.0, 3.0 / std::sqrt(seeds)) << names[k];
    EXPECT_NEAR(s.inside_one_sigma, 0.683, 0.10) << names[k];
  }
}

}  // namespace

TEST(FlowCurveFit, RecoversExactCoefficientsFromNoiselessData) {
  const FlowCurve truth{0.5, 0.9, 1.3};
  const auto fit = fit_flow_curves({synthetic(truth, 0, 0.05, 0.0)});
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_NEAR(fit.a[0].value, 0.5, 1e-9);
  EXPECT_NEAR(fit.b.value, 0.9, 1e-9);
  EXPECT_NEAR(fit.c.value, 1.3, 1e-9);
  EXPECT_LT(fit.chi2, 1e-12);
  EXPECT_NEAR(fit.sigma_c.value, 0.9 / (6 * 1.3), 1e-9);
  EXPECT_EQ(fit.dof, 17u);
  EXPECT_TRUE(fit.warnings.empty());
}

TEST(FlowCurveFit, PullsHaveUnitWidthWithRateErrors) { expect_honest_errors(FlowCurve{0.5, 1.0, 1.0}, 0.05, 0.0); }

TEST(FlowCurveFit, PullsHaveUnitWidthWithStressErrorsOnly) {
  // The DEM's rate scans: the rate is imposed (exact), the stress measured. Effective variance.
  expect_honest_errors(FlowCurve{0.5, 1.0, 1.0}, 0.0, 0.02);
}

TEST(FlowCurveFit, PullsHaveUnitWidthWithBothErrors) { expect_honest_errors(FlowCurve{0.6, 1.0, 1.2}, 0.03, 0.02); }

TEST(FlowCurveFit, SharesBAndCAcrossPackingsAndPropagatesSigmaC) {
  const double b = 1.0, c = 1.0;
  std::vector<FlowCurveData> data;
  const std::vector<double> a_true{0.62, 0.55, 0.48, 0.42};  // all > a_sigma: flowing everywhere
  for (std::size_t i = 0; i < a_true.size(); ++i) {
    data.push_back(synthetic(FlowCurve{a_true[i], b, c}, 11 + static_cast<unsigned>(i), 0.05, 0.0, 0.79 + 0.005 * static_cast<double>(i)));
  }
  const auto fit = fit_flow_curves(data);
  ASSERT_TRUE(fit.converged) << fit.why;
  ASSERT_EQ(fit.a.size(), 4u);
  for (std::size_t i = 0; i < a_true.size(); ++i) {
    EXPECT_NEAR(fit.a[i].value, a_true[i], 4 * fit.a[i].error) << i;
    EXPECT_EQ(fit.phi[i], 0.79 + 0.005 * static_cast<double>(i));
  }
  EXPECT_NEAR(fit.b.value, b, 4 * fit.b.error);
  EXPECT_NEAR(fit.c.value, c, 4 * fit.c.error);
  // σ_c = b/6c: the propagated error against a Monte Carlo over the fit's own (b, c) covariance.
  const std::size_t p = fit.parameter_names.size();
  Eigen::Matrix2d cov;
  cov << fit.covariance[(p - 2) * p + p - 2], fit.covariance[(p - 2) * p + p - 1], fit.covariance[(p - 1) * p + p - 2],
      fit.covariance[(p - 1) * p + p - 1];
  const Eigen::Matrix2d root = cov.llt().matrixL();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  double sum = 0, sum2 = 0;
  constexpr int draws = 20000;
  for (int k = 0; k < draws; ++k) {
    const Eigen::Vector2d d = root * Eigen::Vector2d(normal(rng), normal(rng));
    const double s = (fit.b.value + d[0]) / (6 * (fit.c.value + d[1]));
    sum += s;
    sum2 += s * s;
  }
  const double mc_error = std::sqrt(sum2 / draws - (sum / draws) * (sum / draws));
  EXPECT_NEAR(fit.sigma_c.error, mc_error, 0.05 * mc_error);
  EXPECT_EQ(fit.parameter_names.front(), "a(phi=0.79)");
  EXPECT_NEAR(fit.correlation[0], 1.0, 1e-12);
}

TEST(FlowCurveFit, HoldsABoundAndAgreesWithTheFitWithThatParameterFixed) {
  // Data whose unconstrained fit wants a < 0 (γ̇ from a = −0.15): a must stop at 0, and b, c
  // must then be the weighted linear least-squares fit of γ̇ = −bσ + cσ² (a second method).
  const FlowCurve truth{-0.15, 1.0, 1.0};
  FlowCurveData d;
  d.source = "falling";
  for (double sigma : log_spaced(1.2, 4.0, 12)) {
    d.sigma.push_back(sigma);
    d.gdot.push_back(truth.strain_rate(sigma));
    d.gdot_err.push_back(0.01 * std::fabs(truth.strain_rate(sigma)) + 1e-3);
  }
  const auto fit = fit_flow_curves({d});
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_TRUE(fit.a[0].at_bound);
  EXPECT_EQ(fit.a[0].value, 0.0);
  EXPECT_FALSE(fit.b.at_bound || fit.c.at_bound);
  ASSERT_FALSE(fit.warnings.empty());
  EXPECT_NE(fit.warnings[0].find("a ran to its bound 0"), std::string::npos) << fit.warnings[0];
  Eigen::MatrixXd design(d.sigma.size(), 2);
  Eigen::VectorXd rhs(d.sigma.size());
  for (std::size_t i = 0; i < d.sigma.size(); ++i) {
    const double w = 1.0 / d.gdot_err[i];
    design(i, 0) = -d.sigma[i] * w;
    design(i, 1) = d.sigma[i] * d.sigma[i] * w;
    rhs[i] = d.gdot[i] * w;
  }
  const Eigen::Vector2d bc = design.colPivHouseholderQr().solve(rhs);
  EXPECT_NEAR(fit.b.value, bc[0], 1e-8 * std::fabs(bc[0]));
  EXPECT_NEAR(fit.c.value, bc[1], 1e-8 * std::fabs(bc[1]));
}

TEST(FlowCurveFit, CAtItsBoundIsNoValidModel) {
  FlowCurveData d;  // γ̇ = √σ − σ: no plastic branch
  for (double sigma : log_spaced(0.05, 0.8, 10)) {
    d.sigma.push_back(sigma);
    d.gdot.push_back(std::sqrt(sigma) - sigma - 0.05 * sigma * sigma);
  }
  const auto fit = fit_flow_curves({d});
  EXPECT_TRUE(fit.c.at_bound);
  EXPECT_FALSE(fit.valid_model());
  bool said = false;
  for (const auto& w : fit.warnings) said = said || w.find("c ran to its bound") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(FlowCurveFit, WithoutErrorsTheScatterSetsTheErrors) {
  // Same noise realisation at two amplitudes: the errors (scaled by χ²/dof) scale with it.
  const FlowCurve truth{0.5, 1.0, 1.0};
  auto small = synthetic(truth, 3, 0.02, 0.0), large = synthetic(truth, 3, 0.04, 0.0);
  small.gdot_err.clear();
  large.gdot_err.clear();
  const auto f1 = fit_flow_curves({small}), f2 = fit_flow_curves({large});
  EXPECT_FALSE(f1.errors_given);
  EXPECT_NEAR(f2.b.error / f1.b.error, 2.0, 0.05);
  EXPECT_GT(f1.b.error, 0.0);
}

TEST(FlowCurveFit, RefusesBadDataWithAMessage) {
  const FlowCurve truth{0.5, 1.0, 1.0};
  const auto message = [](const std::vector<FlowCurveData>& data) {
    try {
      (void)fit_flow_curves(data);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto two = synthetic(truth, 0, 0.05, 0.0, 0.8, 2);
  EXPECT_NE(message({two}).find("2 points for 3 parameters"), std::string::npos) << message({two});
  auto nan_sigma = synthetic(truth, 0, 0.05, 0.0);
  nan_sigma.sigma[4] = std::nan("");
  EXPECT_NE(message({nan_sigma}).find("point 5: sigma = nan"), std::string::npos) << message({nan_sigma});
  auto negative = synthetic(truth, 0, 0.05, 0.0);
  negative.sigma[0] = -0.1;
  EXPECT_NE(message({negative}).find("sigma = -0.1"), std::string::npos);
  auto nan_error = synthetic(truth, 0, 0.05, 0.0);
  nan_error.gdot_err[2] = std::nan("");
  EXPECT_NE(message({nan_error}).find("rate error = nan"), std::string::npos) << message({nan_error});
  auto dropped = nan_error;
  EXPECT_EQ(dropped.drop_unestimated_errors(), 1u);
  EXPECT_EQ(dropped.size(), nan_error.size() - 1);
  EXPECT_EQ(dropped.gdot[2], nan_error.gdot[3]);
  EXPECT_EQ(dropped.gdot_err.size(), dropped.size());
  auto nan_rate = synthetic(truth, 0, 0.05, 0.0);
  nan_rate.gdot[1] = std::nan("");
  EXPECT_NE(message({nan_rate}).find("strain rate = nan"), std::string::npos);
  auto jammed = synthetic(truth, 0, 0.05, 0.0);
  jammed.gdot[3] = 0.0;
  EXPECT_NE(message({jammed}).find("a jammed point"), std::string::npos) << message({jammed});
  auto no_errors = synthetic(truth, 0, 0.05, 0.0);
  no_errors.gdot_err.clear();
  EXPECT_NE(message({synthetic(truth, 0, 0.05, 0.0), no_errors}).find("separately"), std::string::npos);
  FlowCurveData one_stress;
  for (int i = 0; i < 5; ++i) {
    one_stress.sigma.push_back(0.3);
    one_stress.gdot.push_back(0.1 + 0.01 * i);
  }
  EXPECT_NE(message({one_stress}).find("do not determine"), std::string::npos) << message({one_stress});
  EXPECT_NE(message({}).find("no data"), std::string::npos);
}

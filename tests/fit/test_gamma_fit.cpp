// The Γ fit from a stress step: the model's own response recovered, the covariance error and
// the profile-likelihood interval agreeing, pulls over seeds, and bad input refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "rheochaos/fit/gamma_fit.hpp"

using namespace rheochaos::fit;

namespace {

// Stable flow at φ = 0.78 (default law, b = c = 1): σ₀ steps 0.3 → 0.4 at the walls of a
// layer L = 1; τ = Γ/γ̇ ≈ 0.05 for Γ = 0.02.
StepExperiment experiment() {
  StepExperiment e;
  e.run.problem.phi = 0.78;
  e.run.problem.drive = rheochaos::base::Drive::constant(0.4);
  e.run.grid.length = 1.0;
  e.run.grid.points = 17;
  e.sigma_before = 0.3;
  return e;
}

std::vector<double> times() {
  std::vector<double> t;
  for (int i = 1; i <= 40; ++i) t.push_back(0.0075 * i);
  return t;
}

StepResponseData synthetic(double Gamma, unsigned seed, double error) {
  StepResponseData d;
  d.source = "synthetic";
  d.t = times();
  StepExperiment tight = experiment();
  tight.run.solver.rtol = 1e-10;
  tight.run.solver.atol = 1e-13;
  d.gdot = step_response(tight, Gamma, d.t);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  for (double& g : d.gdot) g += seed == 0 ? 0.0 : error * normal(rng);
  d.gdot_err.assign(d.t.size(), error);
  return d;
}

}  // namespace

TEST(StepResponse, OvershootsByMoreForLargerGammaAndSettlesOnTheNewRate) {
  // The new stress diffuses in from the walls at frozen microstructure, so γ̇ rises above
  // γ̇(0.4) before w relaxes (rate γ̇/Γ) to bσ: the slower the relaxation, the larger the overshoot.
  const auto e = experiment();
  const auto fc = e.run.problem.model.flow_curve(e.run.problem.phi);
  std::vector<double> t;
  for (int i = 1; i <= 60; ++i) t.push_back(0.01 * i);
  t.push_back(5.0);
  double previous_peak = 0.0;
  for (double Gamma : {0.005, 0.02, 0.08}) {
    const auto g = step_response(e, Gamma, t);
    EXPECT_GT(g.front(), fc.strain_rate(0.3));
    const double peak = *std::max_element(g.begin(), g.end());
    EXPECT_GT(peak, fc.strain_rate(0.4)) << Gamma;
    EXPECT_GT(peak, previous_peak) << Gamma;
    previous_peak = peak;
    EXPECT_NEAR(g.back(), fc.strain_rate(0.4), 1e-6) << Gamma;
  }
}

TEST(GammaFit, RecoversGammaFromTheModelsOwnResponse) {
  const auto fit = fit_gamma_step(synthetic(0.02, 0, 0.002), experiment());
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_NEAR(fit.gamma.value, 0.02, 1e-6);
  EXPECT_LT(fit.chi2, 1e-4);
  EXPECT_GT(fit.gamma.error, 0.0);
  EXPECT_LT(fit.integrations, 60u);
}

TEST(GammaFit, ProfileIntervalAndCovarianceErrorAgree) {
  const auto fit = fit_gamma_step(synthetic(0.02, 7, 0.002), experiment());
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_NEAR(fit.gamma.value, 0.02, 4 * fit.gamma.error);
  ASSERT_TRUE(std::isfinite(fit.profile_lo) && std::isfinite(fit.profile_hi));
  EXPECT_LT(fit.profile_lo, fit.gamma.value);
  EXPECT_GT(fit.profile_hi, fit.gamma.value);
  // Nearly linear in ln Γ at this noise level: the Δχ² = 1 interval is ± one standard error.
  const double half_width = 0.5 * (std::log(fit.profile_hi) - std::log(fit.profile_lo));
  EXPECT_NEAR(half_width, fit.gamma.error / fit.gamma.value, 0.1 * fit.gamma.error / fit.gamma.value);
  EXPECT_NEAR(fit.chi2_dof, 1.0, 3 * std::sqrt(2.0 / 39));
}

TEST(GammaFit, NonUniformSamplesGetIndependentErrorsWithAWarning) {
  // The AR(1) factor counts lags in samples; on a time axis that changes its spacing (a fine
  // then a coarse binning) it would be wrong, so the fit says so and keeps the covariance.
  StepResponseData d;
  d.source = "binned";
  for (int i = 1; i <= 20; ++i) d.t.push_back(0.005 * i);
  for (int i = 1; i <= 20; ++i) d.t.push_back(0.1 + 0.01 * i);
  StepExperiment tight = experiment();
  tight.run.solver.rtol = 1e-10;
  tight.run.solver.atol = 1e-13;
  d.gdot = step_response(tight, 0.02, d.t);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal;
  for (double& g : d.gdot) g += 0.002 * normal(rng);
  const auto fit = fit_gamma_step(d, experiment());
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_EQ(fit.errors_from, ResidualCorrelation::independent);
  EXPECT_DOUBLE_EQ(fit.gamma.error, fit.gamma_err_independent);
  EXPECT_TRUE(std::isnan(fit.correlation.variance_ratio));
  EXPECT_TRUE(std::any_of(fit.warnings.begin(), fit.warnings.end(),
                          [](const std::string& w) { return w.find("not uniformly sampled") != std::string::npos; }));
  // The same data on their first, uniform half: the AR(1) errors.
  d.t.resize(20);
  d.gdot.resize(20);
  const auto uniform = fit_gamma_step(d, experiment());
  EXPECT_EQ(uniform.errors_from, ResidualCorrelation::ar1);
  EXPECT_TRUE(std::isfinite(uniform.correlation.variance_ratio));
}

TEST(GammaFit, StopsAtGammaMinWhenTheDataShowNoTransient) {
  // Data of an (almost) instantaneous relaxation, Γ = 1e-5 ≪ gamma_min: unbounded, ln Γ ran
  // to −∞ (integrations stiffening without end, then Γ = 0 refused). Bounded, the fit stops
  // at gamma_min, flags it and gives only the profile's upper end.
  GammaFitSettings settings;
  settings.gamma_min = 1e-3;
  const auto fit = fit_gamma_step(synthetic(1e-5, 0, 0.002), experiment(), settings);
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_TRUE(fit.gamma.at_bound);
  EXPECT_NEAR(fit.gamma.value, 1e-3, 1e-9);
  EXPECT_TRUE(std::isnan(fit.profile_lo));
  ASSERT_TRUE(std::isfinite(fit.profile_hi));
  EXPECT_GT(fit.profile_hi, 1e-3);
  EXPECT_TRUE(std::any_of(fit.warnings.begin(), fit.warnings.end(),
                          [](const std::string& w) { return w.find("upper limit") != std::string::npos; }));
  EXPECT_LT(fit.integrations, 80u);
}

TEST(GammaFit, RefusesBadData) {
  auto one = synthetic(0.02, 0, 0.002);
  one.t.resize(1), one.gdot.resize(1), one.gdot_err.resize(1);
  EXPECT_THROW((void)fit_gamma_step(one, experiment()), std::invalid_argument);
  auto unordered = synthetic(0.02, 0, 0.002);
  std::swap(unordered.t[3], unordered.t[4]);
  EXPECT_THROW((void)fit_gamma_step(unordered, experiment()), std::invalid_argument);
  auto nan_rate = synthetic(0.02, 0, 0.002);
  nan_rate.gdot[2] = std::nan("");
  EXPECT_THROW((void)fit_gamma_step(nan_rate, experiment()), std::invalid_argument);
  auto rate_control = experiment();
  rate_control.run.problem.bc = rheochaos::model::BoundaryCondition::periodic_rate;
  EXPECT_THROW((void)fit_gamma_step(synthetic(0.02, 0, 0.002), rate_control), std::invalid_argument);
  auto jammed_before = experiment();
  jammed_before.run.problem.phi = 0.81;
  EXPECT_THROW((void)fit_gamma_step(synthetic(0.02, 0, 0.002), jammed_before), std::invalid_argument);
}

// Validation: the Γ fit's reported error is right — pulls (Γ̂ − Γ)/error over many noisy copies
// of the model's own step response have unit width (each fit integrates the model ~20 times),
// for independent noise with given errors and for a single run's noise, correlated in time and
// without errors (the errors for AR(1) noise; independent ones are ~3× too small there).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rheochaos/fit/gamma_fit.hpp"

using namespace rheochaos::fit;

TEST(GammaFitPulls, HaveUnitWidthOverSeeds) {
  StepExperiment e;
  e.run.problem.phi = 0.78;
  e.run.problem.drive = rheochaos::base::Drive::constant(0.4);
  e.run.grid.length = 1.0;
  e.run.grid.points = 17;
  e.sigma_before = 0.3;
  StepResponseData d;
  for (int i = 1; i <= 40; ++i) d.t.push_back(0.0075 * i);
  StepExperiment tight = e;
  tight.run.solver.rtol = 1e-10;
  tight.run.solver.atol = 1e-13;
  const double Gamma = 0.02, error = 0.002;
  const auto exact = step_response(tight, Gamma, d.t);
  d.gdot_err.assign(d.t.size(), error);
  GammaFitSettings settings;
  settings.profile = false;
  settings.gamma_min = 1e-3;
  settings.gamma_max = 0.3;
  settings.scan_points = 5;
  constexpr int seeds = 200;
  double sum = 0, sum2 = 0, inside = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    d.gdot = exact;
    for (double& g : d.gdot) g += error * normal(rng);
    const auto fit = fit_gamma_step(d, e, settings);
    ASSERT_TRUE(fit.converged) << seed << ": " << fit.why;
    const double pull = (fit.gamma.value - Gamma) / fit.gamma.error;
    sum += pull;
    sum2 += pull * pull;
    inside += std::fabs(pull) < 1 ? 1 : 0;
  }
  const double mean = sum / seeds, width = std::sqrt(sum2 / seeds - mean * mean);
  RecordProperty("pull_mean", std::to_string(mean));
  RecordProperty("pull_width", std::to_string(width));
  std::printf("Gamma pulls over %d seeds: mean %.3f, width %.3f, inside one error %.3f\n", seeds, mean, width,
              inside / seeds);
  EXPECT_NEAR(width, 1.0, 0.15);
  EXPECT_NEAR(mean, 0.0, 3.0 / std::sqrt(seeds));
}

TEST(GammaFitPulls, CorrelatedNoiseWithoutErrorsHasUnitWidthWithAR1Errors) {
  StepExperiment e;
  e.run.problem.phi = 0.78;
  e.run.problem.drive = rheochaos::base::Drive::constant(0.4);
  e.run.grid.length = 1.0;
  e.run.grid.points = 17;
  e.sigma_before = 0.3;
  StepResponseData d;
  for (int i = 1; i <= 200; ++i) d.t.push_back(0.0015 * i);
  StepExperiment tight = e;
  tight.run.solver.rtol = 1e-10;
  tight.run.solver.atol = 1e-13;
  // AR(1) noise of stationary std 0.002 and lag-1 correlation 0.8: an integrated correlation
  // time of (1 + ρ)/(1 − ρ) = 9 samples, so independent errors are 3× too small.
  const double Gamma = 0.02, noise = 0.002, rho = 0.8;
  const auto exact = step_response(tight, Gamma, d.t);
  GammaFitSettings settings;
  settings.profile = false;
  settings.gamma_min = 1e-3;
  settings.gamma_max = 0.3;
  settings.scan_points = 5;
  constexpr int seeds = 200;
  double sum = 0, sum2 = 0, inside = 0, sum2_independent = 0, lag1 = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal;
    d.gdot = exact;
    double x = noise * normal(rng);
    for (double& g : d.gdot) {
      g += x;
      x = rho * x + noise * std::sqrt(1 - rho * rho) * normal(rng);
    }
    const auto fit = fit_gamma_step(d, e, settings);
    ASSERT_TRUE(fit.converged) << seed << ": " << fit.why;
    ASSERT_EQ(fit.errors_from, ResidualCorrelation::ar1);
    const double pull = (fit.gamma.value - Gamma) / fit.gamma.error;
    sum += pull;
    sum2 += pull * pull;
    inside += std::fabs(pull) < 1 ? 1 : 0;
    sum2_independent += std::pow((fit.gamma.value - Gamma) / fit.gamma_err_independent, 2);
    lag1 += fit.correlation.lag1;
  }
  const double mean = sum / seeds, width = std::sqrt(sum2 / seeds - mean * mean);
  const double rms_independent = std::sqrt(sum2_independent / seeds);
  RecordProperty("pull_width", std::to_string(width));
  RecordProperty("pull_rms_independent", std::to_string(rms_independent));
  std::printf("Correlated noise, AR(1) error pulls over %d seeds: mean %.3f, width %.3f, inside one error %.3f; "
              "with independent errors rms %.2f; mean lag-1 correlation %.3f\n",
              seeds, mean, width, inside / seeds, rms_independent, lag1 / seeds);
  EXPECT_NEAR(width, 1.0, 0.15);
  EXPECT_NEAR(mean, 0.0, 3.0 / std::sqrt(seeds));
  EXPECT_GT(rms_independent, 2.0);  // what the correction is for
}

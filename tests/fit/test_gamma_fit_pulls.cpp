// Validation: the Γ fit's reported error is right — pulls (Γ̂ − Γ)/error over many noisy copies
// of the model's own step response have unit width (each fit integrates the model ~20 times),
// for independent noise with given errors and for a single run's noise, correlated in time and
// without errors (the errors for AR(1) noise; independent ones are ~3× too small there).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "rheochaos/fit/gamma_fit.hpp"

using namespace rheochaos::fit;

namespace {

constexpr double true_gamma = 0.02;
constexpr int seeds = 200;

// Stable flow at φ = 0.78: σ₀ 0.3 → 0.4 at the walls of a layer L = 1.
StepExperiment experiment() {
  StepExperiment e;
  e.run.problem.phi = 0.78;
  e.run.problem.drive = rheochaos::base::Drive::constant(0.4);
  e.run.grid.length = 1.0;
  e.run.grid.points = 17;
  e.sigma_before = 0.3;
  return e;
}

// `points` samples over t ∈ (0, 0.3] of the exact response at Γ = 0.02.
StepResponseData exact_response(int points) {
  StepResponseData d;
  for (int i = 1; i <= points; ++i) d.t.push_back(0.3 * i / points);
  StepExperiment tight = experiment();
  tight.run.solver.rtol = 1e-10;
  tight.run.solver.atol = 1e-13;
  d.gdot = step_response(tight, true_gamma, d.t);
  return d;
}

struct Pulls {
  double mean = 0, width = 0, inside = 0;  // inside: the fraction with |pull| < 1
  double rms_independent = 0;              // of the pulls with the independent-noise error
  double lag1 = 0;                         // mean residual lag-1 correlation
};

// Fits `seeds` noisy copies (add_noise(rng, gdot) changes the exact rates) and collects pulls.
Pulls pulls_over_seeds(const StepResponseData& exact, const std::function<void(std::mt19937_64&, std::vector<double>&)>& add_noise) {
  GammaFitSettings settings;
  settings.profile = false;
  settings.gamma_min = 1e-3;
  settings.gamma_max = 0.3;
  settings.scan_points = 5;
  double sum = 0, sum2 = 0, inside = 0, sum2_independent = 0, lag1 = 0;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    std::mt19937_64 rng(seed);
    StepResponseData d = exact;
    add_noise(rng, d.gdot);
    const auto fit = fit_gamma_step(d, experiment(), settings);
    EXPECT_TRUE(fit.converged) << seed << ": " << fit.why;
    const double pull = (fit.gamma.value - true_gamma) / fit.gamma.error;
    sum += pull;
    sum2 += pull * pull;
    inside += std::fabs(pull) < 1 ? 1 : 0;
    sum2_independent += std::pow((fit.gamma.value - true_gamma) / fit.gamma_err_independent, 2);
    lag1 += fit.correlation.lag1;
  }
  Pulls p;
  p.mean = sum / seeds;
  p.width = std::sqrt(sum2 / seeds - p.mean * p.mean);
  p.inside = inside / seeds;
  p.rms_independent = std::sqrt(sum2_independent / seeds);
  p.lag1 = lag1 / seeds;
  return p;
}

}  // namespace

TEST(GammaFitPulls, HaveUnitWidthOverSeeds) {
  constexpr double error = 0.002;
  StepResponseData exact = exact_response(40);
  exact.gdot_err.assign(exact.t.size(), error);
  const Pulls p = pulls_over_seeds(exact, [&](std::mt19937_64& rng, std::vector<double>& gdot) {
    std::normal_distribution<double> normal;
    for (double& g : gdot) g += error * normal(rng);
  });
  RecordProperty("pull_mean", std::to_string(p.mean));
  RecordProperty("pull_width", std::to_string(p.width));
  std::printf("Gamma pulls over %d seeds: mean %.3f, width %.3f, inside one error %.3f\n", seeds, p.mean, p.width, p.inside);
  EXPECT_NEAR(p.width, 1.0, 0.15);
  EXPECT_NEAR(p.mean, 0.0, 3.0 / std::sqrt(seeds));
}

TEST(GammaFitPulls, CorrelatedNoiseWithoutErrorsHasUnitWidthWithAR1Errors) {
  // AR(1) noise of stationary std 0.002 and lag-1 correlation 0.8: an integrated correlation
  // time of (1 + ρ)/(1 − ρ) = 9 samples, so independent errors are 3× too small.
  constexpr double noise = 0.002, rho = 0.8;
  const Pulls p = pulls_over_seeds(exact_response(200), [&](std::mt19937_64& rng, std::vector<double>& gdot) {
    std::normal_distribution<double> normal;
    double x = noise * normal(rng);
    for (double& g : gdot) {
      g += x;
      x = rho * x + noise * std::sqrt(1 - rho * rho) * normal(rng);
    }
  });
  RecordProperty("pull_width", std::to_string(p.width));
  RecordProperty("pull_rms_independent", std::to_string(p.rms_independent));
  std::printf("Correlated noise, AR(1) error pulls over %d seeds: mean %.3f, width %.3f, inside one error %.3f; "
              "with independent errors rms %.2f; mean lag-1 correlation %.3f\n",
              seeds, p.mean, p.width, p.inside, p.rms_independent, p.lag1);
  EXPECT_NEAR(p.width, 1.0, 0.15);
  EXPECT_NEAR(p.mean, 0.0, 3.0 / std::sqrt(seeds));
  EXPECT_GT(p.rms_independent, 2.0);  // what the correction is for
}

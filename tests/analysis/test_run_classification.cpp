// Classification of model runs: stationary flow below the unstable window, a limit cycle inside
// it (periodic, with the period of its own time series), and the sampled series not changing
// the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rheochaos/analysis/run_classification.hpp"

namespace {

using namespace rheochaos;
using analysis::DynamicsClass;

pde::Run paper_run(double sigma0, int points) {
  pde::Run run;  // φ = 0.7975, Γ = 1e-3, L = 10, walls, fd2
  run.grid.scheme = pde::Scheme::fd2;  // pinned (the former default scheme)
  run.problem.drive = rheochaos::base::Drive::constant(sigma0);
  run.grid.points = points;
  return run;
}

TEST(RunClassification, BelowTheWindowFlowIsStationary) {
  const auto r = analysis::classify_run(paper_run(0.05, 21), {});
  EXPECT_EQ(r.classification.kind, DynamicsClass::stationary);
  EXPECT_LT(r.lyapunov.lambda[0], 0.0);
  EXPECT_LT(r.std_gdot, 1e-8);
  EXPECT_GT(r.mean_gdot, 0.0);
}

TEST(RunClassification, NearTheWindowsEdgeTheAutomaticSamplingStillFillsTheSeries) {
  // φ = 0.8144, σ₀ = 0.00305: the onset frequency is 0.0032 (period 1935), and period/20 gave
  // 5 samples over the averaging time — the classification refused the run (found by a sweep).
  pde::Run run = paper_run(0.003046989570903508, 32);
  run.problem.phi = 0.8143870967741935;
  analysis::RunClassification r;
  ASSERT_NO_THROW(r = analysis::classify_run(run, {}));
  EXPECT_GE(r.mean_gdot_series.size(), 100u);
  EXPECT_LE(r.sample_interval, 500.0 / 100);
}

TEST(RunClassification, InsideTheWindowALimitCycleIsPeriodic) {
  // A transient of 300: after the default 200 a decaying sideband of the approach to the cycle
  // (ω = 1.71 next to the fundamental 1.61, 1.4·10⁻⁸ of its power) can still pass as a peak;
  // it is gone by 300 (and at 400), whatever the Newton solver.
  analysis::RunClassificationSettings settings;
  settings.lyapunov.transient = 300;
  const auto r = analysis::classify_run(paper_run(0.15, 21), settings);
  const auto& c = r.classification;
  ASSERT_EQ(c.kind, DynamicsClass::periodic) << analysis::to_string(c.kind);
  ASSERT_TRUE(c.period.has_value());
  // The period is the series' own: ⟨γ̇⟩ one period later is ⟨γ̇⟩ again.
  const auto& x = r.mean_gdot_series;
  const auto lag = static_cast<std::size_t>(std::lround(*c.period / r.sample_interval));
  double worst = 0;
  for (std::size_t i = 0; i + lag < x.size(); ++i) worst = std::max(worst, std::abs(x[i + lag] - x[i]));
  EXPECT_LT(worst, 0.1 * r.std_gdot) << "period " << *c.period;
  EXPECT_GT(*c.period, 2.0);
  EXPECT_LT(*c.period, 6.0);
  EXPECT_GT(r.std_gdot, 1e-3);
  ASSERT_TRUE(c.zero_one_K.has_value());
  EXPECT_LT(*c.zero_one_K, 0.5);
  // The spectrum's dominant line is a harmonic of the period's frequency, and agrees.
  ASSERT_TRUE(r.omega_peak.has_value());
  const double harmonic = *r.omega_peak * *c.period / (2 * std::numbers::pi);
  EXPECT_NEAR(harmonic, std::round(harmonic), 0.02) << "omega_peak " << *r.omega_peak;
  EXPECT_GE(std::round(harmonic), 1.0);
  EXPECT_TRUE(c.notes.empty()) << c.notes.front();
}

// Samples are interpolated output times: the integration, hence λ, is the same without them.
TEST(RunClassification, SamplingDoesNotChangeTheTrajectory) {
  auto settings = analysis::RunClassificationSettings{};
  settings.lyapunov.transient = 20;
  settings.lyapunov.min_time = 0;
  settings.lyapunov.max_time = 50;
  const auto run = paper_run(0.15, 21);
  const auto classified = analysis::classify_run(run, settings);
  const auto alone = analysis::lyapunov_spectrum(run, settings.lyapunov);
  EXPECT_EQ(classified.lyapunov.lambda, alone.lambda);
  EXPECT_EQ(classified.lyapunov.final_state, alone.final_state);
  EXPECT_EQ(classified.mean_gdot_series.size(),
            static_cast<std::size_t>(std::floor(50 / classified.sample_interval + 1e-9)));
  EXPECT_LT(classified.sample_interval, 0.25) << "2 pi/(20 onset frequency)";
}

}  // namespace

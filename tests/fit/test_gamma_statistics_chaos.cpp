// The statistics fit on a chaotic run (validation label: ≈ 5 s in Release): the sweep's chaotic
// point on 16 nodes (λ₁ = 0.59 ± 0.04), data t = 200 … 400 from perturbation seed 2, the fit's
// runs from seed 1002, the spectral centroid. χ² is rugged, so Γ is a zoomed parabola's vertex,
// and the interval is narrowed because the parabola averages the model runs' noise
// (GammaStatisticsFit::interval_narrowing). The calibration over 200 seeds is
// scripts/gamma_statistics_round_trips.py chaotic16 (README).
#include <gtest/gtest.h>

#include <cmath>

#include "rheochaos/fit/gamma_statistics_fit.hpp"

using namespace rheochaos::fit;

TEST(GammaStatisticsChaos, RuggedFitIsSmoothedAndNarrowedByTheModelsVariance) {
  const auto experiment = [](std::uint64_t seed) {
    StressRunExperiment e;
    e.run.problem.phi = 0.7993333;
    e.run.problem.drive = rheochaos::base::Drive::constant(0.2511886);
    e.run.grid.length = 10.0;
    e.run.grid.points = 16;
    e.run.problem.initial.perturbation.seed = seed;
    e.transient = 200.0;
    return e;
  };
  RateSeriesData data;
  data.source = "chaotic";
  data.gdot = stress_run_rate(experiment(2), 1e-3, 0.1, 2000);
  for (std::size_t i = 0; i < data.gdot.size(); ++i) data.t.push_back(200.0 + 0.1 * static_cast<double>(i));
  GammaStatisticsSettings s;
  s.gamma_min = 5e-4;
  s.gamma_max = 2e-3;
  s.scan_points = 5;
  s.frequency = FrequencyStatistic::centroid;
  const auto fit = fit_gamma_statistics(data, experiment(1002), s);
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_TRUE(fit.rugged);
  ASSERT_TRUE(fit.smoothed);
  EXPECT_NEAR(fit.gamma.value, 1e-3, 3.0 * fit.gamma.error);
  // κ = e_model²/e_data² of the same process: of order 1 (8-block errors scatter by ~25 %).
  EXPECT_GT(fit.model_variance_ratio, 0.2);
  EXPECT_LT(fit.model_variance_ratio, 5.0);
  // √((1 + κ/N)/(1 + κ)) with N ≥ 12 runs in the last parabola's bracket.
  const double data_only = 1.0 / std::sqrt(1.0 + fit.model_variance_ratio);
  EXPECT_GT(fit.interval_narrowing, data_only);
  EXPECT_LT(fit.interval_narrowing, data_only * std::sqrt(1.0 + fit.model_variance_ratio / 12.0));
  EXPECT_NEAR(fit.gamma.error, 0.5 * fit.gamma.value * std::log(fit.profile_hi / fit.profile_lo), 1e-12);
}

// Γ from the statistics of a stress-controlled run: the summary statistics and their errors,
// the round trip on the model's own periodic run, the warnings, and bad input refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "rheochaos/analysis/power_spectrum.hpp"
#include "rheochaos/analysis/series_statistics.hpp"
#include "rheochaos/fit/gamma_statistics_fit.hpp"

using namespace rheochaos::fit;

namespace {

// φ = 0.7975, σ₀ = 0.17 (inside the unstable window), walls, L = 10, 32 nodes: at Γ = 10⁻³ the
// run is periodic (period 3.51, ⟨γ̇⟩ = 0.050, std 0.0053) after t ≈ 50; one run of 200 time
// units costs ≈ 0.06 s.
StressRunExperiment experiment(std::uint64_t seed = 1) {
  StressRunExperiment e;
  e.run.problem.drive = rheochaos::base::Drive::constant(0.17);
  e.run.grid.length = 10.0;
  e.run.grid.points = 32;
  e.run.problem.initial.perturbation.seed = seed;
  e.transient = 100.0;
  return e;
}

// The model's own series at Γ from another initial perturbation (seed 2): the same attractor
// in another phase, as a second experiment would see it.
RateSeriesData synthetic(double Gamma, const StressRunExperiment& e = experiment(2), std::size_t samples = 1000) {
  RateSeriesData d;
  d.source = "synthetic";
  d.gdot = stress_run_rate(e, Gamma, 0.1, samples);
  for (std::size_t i = 0; i < samples; ++i) d.t.push_back(100.0 + 0.1 * static_cast<double>(i));
  return d;
}

GammaStatisticsSettings narrow_scan(double lo, double hi, int points = 5) {
  GammaStatisticsSettings s;
  s.gamma_min = lo;
  s.gamma_max = hi;
  s.scan_points = points;
  return s;
}

}  // namespace

TEST(SeriesStatistics, SineWaveMeanStdAndFrequencyWithinTheirErrors) {
  // x = 2 + 0.5 sin(1.3 t + 0.4), 4000 samples at Δt = 0.05: std 0.5/√2, ω = 1.3.
  std::vector<double> x;
  for (int i = 0; i < 4000; ++i) x.push_back(2.0 + 0.5 * std::sin(1.3 * 0.05 * i + 0.4));
  const auto s = rheochaos::analysis::series_statistics(x, 0.05);
  EXPECT_NEAR(s.mean, 2.0, 3 * s.mean_err + 1e-12);
  EXPECT_LT(s.mean_err, 0.01);
  EXPECT_NEAR(s.std, 0.5 / std::numbers::sqrt2, 3 * s.std_err + 1e-12);
  ASSERT_TRUE(s.omega.has_value());
  EXPECT_NEAR(*s.omega, 1.3, 3 * s.omega_err);
  // The floor: 0.02 resolutions of the whole series (2π/200).
  EXPECT_GE(s.omega_err, 0.02 * 2 * std::numbers::pi / 200.0 * (1 - 1e-9));
  EXPECT_NEAR(s.samples_per_period, 2 * std::numbers::pi / (1.3 * 0.05), 0.5);
  EXPECT_THROW((void)rheochaos::analysis::series_statistics(std::span<const double>(x).first(40), 0.05),
               std::invalid_argument);
}

TEST(SeriesStatistics, BlockValuesGiveTheErrorsAndTheCentroidIsTheLinesFrequency) {
  // A sine whose amplitude and frequency drift a little, so that the blocks differ.
  std::vector<double> x;
  for (int i = 0; i < 4000; ++i) {
    const double t = 0.05 * i;
    x.push_back(2.0 + (0.5 + 0.05 * std::sin(0.011 * t)) * std::sin((1.3 + 0.02 * std::cos(0.007 * t)) * t));
  }
  const auto s = rheochaos::analysis::series_statistics(x, 0.05);
  ASSERT_EQ(s.block_mean.size(), 8u);
  ASSERT_EQ(s.block_std.size(), 8u);
  ASSERT_EQ(s.block_centroid.size(), 8u);
  const auto error = [](const std::vector<double>& v) {
    double m = 0, q = 0;
    for (double a : v) m += a / static_cast<double>(v.size());
    for (double a : v) q += (a - m) * (a - m);
    return std::sqrt(q / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
  };
  EXPECT_NEAR(error(s.block_mean), s.mean_err, 1e-12 * s.mean_err);
  EXPECT_NEAR(error(s.block_std), s.std_err, 1e-9 * s.std_err);
  EXPECT_NEAR(error(s.block_centroid), s.omega_centroid_err, 1e-12 * s.omega_centroid_err);
  EXPECT_GT(s.omega_centroid_err, 0.0);
  // The Hann window's leakage is symmetric about the line: the centroid is the line's ω.
  EXPECT_NEAR(s.omega_centroid, 1.3, 0.03);
}

TEST(SeriesStatistics, NoiseMaximaAreNotAFrequency) {
  // White noise: the raw periodogram has maxima of prominence > 10 somewhere, but the blocks
  // do not share them, so there is no frequency with an error.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal(0.05, 0.01);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(8192);
    for (double& v : x) v = normal(rng);
    const auto s = rheochaos::analysis::series_statistics(x, 1.0);
    EXPECT_TRUE(!s.omega || std::isnan(s.omega_err)) << trial << ": omega " << *s.omega << " +- " << s.omega_err;
    EXPECT_NEAR(s.std, 0.01, 5 * s.std_err);
  }
}

namespace {

// 0.5 sin(0.7 t) + 2 sin(ω t), 8000 samples at Δt = 0.05: a weak slow line under a strong one.
std::vector<double> slow_and_strong_line(double omega) {
  std::vector<double> x;
  for (int i = 0; i < 8000; ++i) {
    const double t = 0.05 * i;
    x.push_back(0.5 * std::sin(0.7 * t) + 2.0 * std::sin(omega * t));
  }
  return x;
}

}  // namespace

TEST(SeriesStatistics, TheBandPicksTheLargestPeakWithinIt) {
  // x = 0.5 sin(0.7 t) + 2 sin(4.1 t): the largest peak is 4.1, the largest below ω = 2 is 0.7.
  const std::vector<double> x = slow_and_strong_line(4.1);
  const auto whole = rheochaos::analysis::series_statistics(x, 0.05);
  ASSERT_TRUE(whole.omega.has_value());
  EXPECT_NEAR(*whole.omega, 4.1, 3 * whole.omega_err);
  rheochaos::analysis::SeriesStatisticsSettings below;
  below.omega_max = 2.0;
  const auto low = rheochaos::analysis::series_statistics(x, 0.05, below);
  ASSERT_TRUE(low.omega.has_value());
  EXPECT_NEAR(*low.omega, 0.7, 3 * low.omega_err);
  EXPECT_LT(low.omega_err, 0.01);
  EXPECT_DOUBLE_EQ(low.samples_per_period, 2 * std::numbers::pi / (*low.omega * 0.05));
  rheochaos::analysis::SeriesStatisticsSettings above;
  above.omega_min = 2.0;
  const auto high = rheochaos::analysis::series_statistics(x, 0.05, above);
  ASSERT_TRUE(high.omega.has_value());
  EXPECT_DOUBLE_EQ(*high.omega, *whole.omega);
  rheochaos::analysis::SeriesStatisticsSettings empty;  // a band without a line
  empty.omega_min = 1.5;
  empty.omega_max = 3.0;
  EXPECT_FALSE(rheochaos::analysis::series_statistics(x, 0.05, empty).omega.has_value());
}

TEST(SeriesStatistics, TheSamplingCheckJudgesTheBandsPeak) {
  // 0.5 sin(0.7 t) + 2 sin(7 t) at Δt = 0.05: the fast line's period spans 18 samples (fewer
  // than 20: a warning); below ω = 2 the slow line's spans 180, and the check is about it.
  const std::vector<double> x = slow_and_strong_line(7.0);
  const auto whole = rheochaos::analysis::series_statistics(x, 0.05);
  ASSERT_TRUE(whole.sampling_warning.has_value());
  EXPECT_NE(whole.sampling_warning->find("too coarsely"), std::string::npos) << *whole.sampling_warning;
  rheochaos::analysis::SeriesStatisticsSettings below;
  below.omega_max = 2.0;
  const auto low = rheochaos::analysis::series_statistics(x, 0.05, below);
  EXPECT_FALSE(low.sampling_warning.has_value()) << *low.sampling_warning;
  EXPECT_NEAR(low.samples_per_period, 2 * std::numbers::pi / (0.7 * 0.05), 1.0);
}

TEST(SeriesStatistics, TheBandKeepsBroadBandNoiseOutOfTheCentroid) {
  // A slow oscillation (ω = 0.3, amplitude 1) under white noise of std 1 up to the Nyquist
  // frequency 10π, like the collisional noise over a DEM run's oscillation: the whole
  // spectrum's centroid is the noise's (≈ 5π), the band's below ω = 1 is the oscillation's.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x;
  for (int i = 0; i < 16384; ++i) x.push_back(std::sin(0.3 * 0.1 * i) + noise(rng));
  const auto whole = rheochaos::analysis::series_statistics(x, 0.1);
  EXPECT_GT(whole.omega_centroid, 10.0);
  rheochaos::analysis::SeriesStatisticsSettings band;
  band.omega_max = 1.0;
  const auto s = rheochaos::analysis::series_statistics(x, 0.1, band);
  ASSERT_EQ(s.block_centroid.size(), 8u);
  EXPECT_TRUE(std::isfinite(s.omega_centroid_err));
  // The noise in the band (1/(10π) of its power, flat over [0, 1]) pulls the centroid from
  // 0.3 towards 0.5 by a few hundredths.
  EXPECT_NEAR(s.omega_centroid, 0.3, 0.05);
  EXPECT_LT(s.omega_centroid_err, 0.05);
  ASSERT_TRUE(s.omega.has_value());
  EXPECT_NEAR(*s.omega, 0.3, 3 * s.omega_err + 1e-3);
  // The band's centroid is the spectrum's restricted to it; the full band, the whole one.
  const auto spectrum = rheochaos::analysis::periodogram(x, 0.1);
  EXPECT_DOUBLE_EQ(rheochaos::analysis::spectral_centroid(spectrum, 0.0, 1e9), rheochaos::analysis::spectral_centroid(spectrum));
  EXPECT_LT(rheochaos::analysis::spectral_centroid(spectrum, 0.0, 1.0), 1.0);
  EXPECT_TRUE(std::isnan(rheochaos::analysis::spectral_centroid(spectrum, 1e6, 2e6)));
}

TEST(SeriesStatistics, RefusesABadBandNamingTheEdge) {
  std::vector<double> x;
  for (int i = 0; i < 4000; ++i) x.push_back(std::sin(1.3 * 0.05 * i));
  const auto message = [&](double lo, double hi) {
    rheochaos::analysis::SeriesStatisticsSettings band;
    band.omega_min = lo;
    band.omega_max = hi;
    try {
      (void)rheochaos::analysis::series_statistics(x, 0.05, band);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message(-1.0, 0.0).find("omega_min = -1"), std::string::npos) << message(-1.0, 0.0);
  EXPECT_NE(message(0.0, -2.0).find("omega_max = -2"), std::string::npos) << message(0.0, -2.0);
  EXPECT_NE(message(2.0, 1.0).find("omega_max = 1 is not above omega_min = 2"), std::string::npos) << message(2.0, 1.0);
  EXPECT_NE(message(std::nan(""), 0.0).find("omega_min = nan"), std::string::npos) << message(std::nan(""), 0.0);
  EXPECT_EQ(message(0.5, 0.0), "no exception");  // omega_max = 0: up to the Nyquist frequency
}

TEST(GammaStatisticsFit, RecoversGammaFromTheModelsOwnPeriodicRun) {
  const auto fit = fit_gamma_statistics(synthetic(1e-3), experiment(1), narrow_scan(5e-4, 2e-3));
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_FALSE(fit.gamma.at_bound);
  ASSERT_EQ(fit.statistics.size(), 3u);
  EXPECT_EQ(fit.statistics[2].name, "omega_peak");
  EXPECT_EQ(fit.dof, 2u);
  // Within the reported error (the profile interval, χ² + 1) and a tight one.
  EXPECT_LE(fit.profile_lo, 1e-3);
  EXPECT_GE(fit.profile_hi, 1e-3);
  EXPECT_NEAR(fit.gamma.value, 1e-3, fit.gamma.error);
  EXPECT_LT(fit.gamma.error, 1e-5);
  EXPECT_LT(fit.chi2_dof, 3.0);
  EXPECT_TRUE(fit.warnings.empty()) << fit.warnings.front();
  EXPECT_EQ(fit.model_gdot.size(), 1000u);
  // The profile holds every evaluation, in increasing Γ, and its minimum is the fit.
  ASSERT_GE(fit.profile.size(), 5u);
  for (std::size_t k = 1; k < fit.profile.size(); ++k) EXPECT_LT(fit.profile[k - 1].gamma, fit.profile[k].gamma);
  for (const auto& p : fit.profile) EXPECT_GE(p.chi2, fit.chi2);
  EXPECT_EQ(fit.integrations, fit.profile.size() + 1);
  EXPECT_EQ(fit.delta_chi2, 1.0);
  EXPECT_FALSE(fit.rugged);
}

TEST(GammaStatisticsFit, TheSpectralCentroidRecoversGammaToo) {
  GammaStatisticsSettings settings = narrow_scan(5e-4, 2e-3);
  settings.frequency = FrequencyStatistic::centroid;
  const auto fit = fit_gamma_statistics(synthetic(1e-3), experiment(1), settings);
  ASSERT_TRUE(fit.converged) << fit.why;
  ASSERT_EQ(fit.statistics.size(), 3u);
  EXPECT_EQ(fit.statistics[2].name, "omega_centroid");
  EXPECT_NEAR(fit.gamma.value, 1e-3, fit.gamma.error);
  EXPECT_LT(fit.gamma.error, 2e-5);
  EXPECT_EQ(frequency_statistic_from_name("centroid"), FrequencyStatistic::centroid);
  EXPECT_THROW((void)frequency_statistic_from_name("median"), std::invalid_argument);
}

TEST(GammaStatisticsFit, AModelThatMissesTheDataScalesTheIntervalByChi2PerDof) {
  // The same run with every rate 3 % higher: the frequency still says Γ = 10⁻³, the mean and
  // the standard deviation cannot follow (pulls ≈ 6 and 5), so χ²/dof ≫ 1 and the interval is
  // where χ² rises by χ²/dof.
  RateSeriesData d = synthetic(1e-3);
  for (double& g : d.gdot) g *= 1.03;
  const auto fit = fit_gamma_statistics(d, experiment(1), narrow_scan(5e-4, 2e-3));
  ASSERT_TRUE(fit.converged) << fit.why;
  EXPECT_GT(fit.chi2_dof, 10.0);
  EXPECT_DOUBLE_EQ(fit.delta_chi2, fit.chi2_dof);
  EXPECT_LE(fit.profile_lo, fit.gamma.value);
  EXPECT_GE(fit.profile_hi, fit.gamma.value);
  EXPECT_GT(fit.gamma.error, 5e-6);  // the unscaled interval of the round trip: 2.2e-6
  bool warned = false;
  for (const auto& w : fit.warnings) warned = warned || w.find("do not describe the data") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(GammaStatisticsFit, MinimumAtTheScansEndIsFlaggedAndNotConverged) {
  const auto fit = fit_gamma_statistics(synthetic(1e-3), experiment(1), narrow_scan(2e-3, 4e-3, 3));
  EXPECT_FALSE(fit.converged);
  EXPECT_TRUE(fit.gamma.at_bound);
  EXPECT_DOUBLE_EQ(fit.gamma.value, 2e-3);
  bool warned = false;
  for (const auto& w : fit.warnings) warned = warned || w.find("end of the scanned range") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(GammaStatisticsFit, DataWithoutAPeakLeaveTheFrequencyOutWithAWarning) {
  // Stable flow at φ = 0.78, σ₀ = 0.3 without a perturbation: a constant series, in the data
  // and in the model at every Γ. (With one, the decaying remnant at t = 100, std/mean 1–4·10⁻⁸
  // — the slowest diffusive mode decays at ≈ 1/L² — still shows its damped frequency 0.25 and
  // makes the model's std depend on Γ.)
  StressRunExperiment stable = experiment(2);
  stable.run.problem.phi = 0.78;
  stable.run.problem.drive = rheochaos::base::Drive::constant(0.3);
  stable.run.problem.initial.perturbation.kind = rheochaos::pde::PerturbationKind::none;
  const StressRunExperiment& model = stable;
  const auto fit = fit_gamma_statistics(synthetic(1e-2, stable, 256), model, narrow_scan(1e-3, 1e-1, 3));
  ASSERT_EQ(fit.statistics.size(), 2u);
  EXPECT_EQ(fit.dof, 1u);
  // The model's mean is γ̇(σ₀) and its std 0 whatever Γ, so nothing determines Γ and the fit
  // says so rather than report the flat χ²'s minimum.
  EXPECT_FALSE(fit.converged);
  EXPECT_NE(fit.why.find("do not determine Gamma"), std::string::npos) << fit.why;
  bool warned = false;
  for (const auto& w : fit.warnings) warned = warned || w.find("no peak: the frequency is left out") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(GammaStatisticsFit, TheBandIsRecordedAndAPeakOutsideItIsLeftOut) {
  // The periodic run's line is at ω = 2π/3.51 = 1.79. A band [0, 5] keeps it; a band [0, 1]
  // has no peak: the frequency is left out, with a warning. What is checked is which statistics
  // enter, not Γ, so the scan is 3 points beside the true Γ (its end is the minimum: no search).
  GammaStatisticsSettings settings = narrow_scan(2e-3, 4e-3, 3);
  settings.statistics.omega_max = 5.0;
  const RateSeriesData data = synthetic(1e-3);
  const auto banded = fit_gamma_statistics(data, experiment(1), settings);
  EXPECT_DOUBLE_EQ(banded.omega_max, 5.0);
  ASSERT_EQ(banded.statistics.size(), 3u);
  EXPECT_EQ(banded.statistics[2].name, "omega_peak");
  EXPECT_NEAR(banded.statistics[2].data, 2 * std::numbers::pi / 3.51, 0.01);
  settings.statistics.omega_max = 1.0;
  const auto outside = fit_gamma_statistics(data, experiment(1), settings);
  EXPECT_EQ(outside.statistics.size(), 2u);
  bool warned = false;
  for (const auto& w : outside.warnings) warned = warned || w.find("no peak in the band omega = [0, 1]") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(GammaStatisticsFit, RefusesBadDataNamingTheValue) {
  const auto expect_message = [](const RateSeriesData& d, const std::string& part) {
    try {
      (void)fit_gamma_statistics(d, experiment(), narrow_scan(5e-4, 2e-3));
      ADD_FAILURE() << "no exception for " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  RateSeriesData d;
  d.source = "run.csv";
  for (int i = 0; i < 300; ++i) d.t.push_back(0.1 * i), d.gdot.push_back(0.05 + 0.01 * std::sin(0.5 * i));
  RateSeriesData short_series = d;
  short_series.t.resize(20);
  short_series.gdot.resize(20);
  expect_message(short_series, "20 samples");
  RateSeriesData with_nan = d;
  with_nan.gdot[7] = std::nan("");
  expect_message(with_nan, "nan");
  RateSeriesData uneven = d;
  uneven.t[100] += 0.05;
  expect_message(uneven, "not uniformly sampled");
  try {  // fit gamma has no --resample: the library's message names no CLI flag
    (void)fit_gamma_statistics(uneven, experiment(), narrow_scan(5e-4, 2e-3));
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).find("--resample"), std::string::npos) << e.what();
  }
  RateSeriesData sizes = d;
  sizes.gdot.pop_back();
  expect_message(sizes, "run.csv");
  // Bad experiments and settings.
  StressRunExperiment rate = experiment();
  rate.run.problem.bc = rheochaos::model::BoundaryCondition::periodic_rate;
  EXPECT_THROW((void)fit_gamma_statistics(d, rate), std::invalid_argument);
  StressRunExperiment no_transient = experiment();
  no_transient.transient = 0.0;
  EXPECT_THROW((void)fit_gamma_statistics(d, no_transient), std::invalid_argument);
  EXPECT_THROW((void)fit_gamma_statistics(d, experiment(), narrow_scan(2e-3, 1e-3)), std::invalid_argument);
}

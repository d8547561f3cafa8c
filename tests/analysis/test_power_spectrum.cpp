// The power spectrum C(ω) as the paper defines it, Welch's estimate, and their normalisation:
// Parseval, the Wiener–Khinchin identity between the two, and an analytic spectrum.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "rheochaos/analysis/log_binning.hpp"
#include "rheochaos/analysis/power_spectrum.hpp"
#include "signals.hpp"

using namespace rheochaos::analysis;

namespace {

double density_sum(const Spectrum& s) {
  double sum = 0.0;
  for (double d : s.density) sum += d * s.domega;
  return sum;
}

}  // namespace

TEST(Autocorrelation, EqualsTheDefiningSumAndStartsAtTheVariance) {
  const auto x = test::ar1(37, 0.7, 1.0, 5);
  const auto c = autocorrelation(x);
  ASSERT_EQ(c.size(), x.size());
  double mean = 0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    double s = 0;
    for (std::size_t i = 0; i + k < x.size(); ++i) s += (x[i] - mean) * (x[i + k] - mean);
    EXPECT_NEAR(c[k], s / static_cast<double>(x.size()), 1e-13) << "lag " << k;
  }
}

TEST(PowerSpectrum, ParsevalSumOfDensityTimesDomegaIsTheVariance) {
  for (std::size_t n : {16u, 101u, 1000u, 4096u}) {
    const auto x = test::ar1(n, 0.9, 0.3, static_cast<unsigned>(n));
    const auto s = power_spectrum(x, 0.05);
    ASSERT_EQ(s.omega.size(), n + 1);
    EXPECT_NEAR(s.omega.back(), std::numbers::pi / 0.05, 1e-9);  // ends on the Nyquist frequency
    EXPECT_NEAR(density_sum(s), s.variance, 1e-12 * s.variance) << "N = " << n;
    // and the paper's C: (1/π) ∫₀^{ω_N} C dω by the trapezoid rule
    double trapezoid = 0;
    for (std::size_t j = 0; j < s.c.size(); ++j) trapezoid += s.c[j] * ((j == 0 || j + 1 == s.c.size()) ? 0.5 : 1.0);
    EXPECT_NEAR(trapezoid * s.domega / std::numbers::pi, s.variance, 1e-12 * s.variance);
  }
}

TEST(PowerSpectrum, FourierTransformOfAutocorrelationIsThePeriodogramAtEvenPoints) {
  // Wiener–Khinchin for finite series: two routes (DCT-I of the autocorrelation; FFT of the data).
  for (std::size_t n : {64u, 255u}) {
    const auto x = test::ar1(n, 0.5, 1.0, 9);
    const auto c = power_spectrum(x, 0.1);
    const auto p = periodogram(x, 0.1);
    ASSERT_EQ(p.c.size(), n / 2 + 1);
    for (std::size_t k = 0; k < p.c.size(); ++k) {
      EXPECT_NEAR(c.c[2 * k], p.c[k], 1e-12 * c.variance) << "N = " << n << ", k = " << k;
      EXPECT_DOUBLE_EQ(c.omega[2 * k], p.omega[k]);
    }
    EXPECT_NEAR(density_sum(p), p.variance, 1e-12 * p.variance);
  }
}

TEST(PowerSpectrum, SineWithWholePeriodsHasItsVarianceInOneLine) {
  // A sin(ω₀t) over 8 whole periods: C(ω₀) = A² T/4, all of the variance A²/2 in that bin.
  const double dt = 0.01, omega0 = 2 * std::numbers::pi;
  const std::size_t n = 800;
  const auto x = test::tones(n, dt, {{omega0, 1.5}});
  const auto p = periodogram(x, dt);
  const std::size_t k = 8;
  EXPECT_NEAR(p.omega[k], omega0, 1e-12);
  EXPECT_NEAR(p.c[k], 1.5 * 1.5 * (static_cast<double>(n) * dt) / 4, 1e-9);
  EXPECT_NEAR(p.density[k] * p.domega, 1.5 * 1.5 / 2, 1e-12);
}

TEST(SpectralCentroid, TwoWholePeriodLinesGiveTheirPowerWeightedFrequency) {
  // Lines at 8 and 21 whole periods with amplitudes 1.5 and 0.5: their powers are A²/2, so the
  // centroid is (2.25 ω₁ + 0.25 ω₂)/2.5 exactly (the boxcar periodogram has no leakage here).
  const double dt = 0.01, w1 = 2 * std::numbers::pi, w2 = 21.0 / 8.0 * w1;
  const auto x = test::tones(800, dt, {{w1, 1.5}, {w2, 0.5}});
  EXPECT_NEAR(spectral_centroid(periodogram(x, dt)), (2.25 * w1 + 0.25 * w2) / 2.5, 1e-10);
}

TEST(SpectralCentroid, WhiteNoiseCentresOnHalfTheNyquistFrequency) {
  const auto x = test::ar1(1 << 14, 0.0, 1.0, 11);
  const double dt = 0.5;
  EXPECT_NEAR(spectral_centroid(welch_spectrum(x, dt)), 0.5 * std::numbers::pi / dt, 0.02 * std::numbers::pi / dt);
}

TEST(SpectralCentroid, ASpectrumWithoutPowerHasNone) {
  const std::vector<double> constant(64, 3.0);
  EXPECT_TRUE(std::isnan(spectral_centroid(periodogram(constant, 1.0))));
}

TEST(WelchSpectrum, AveragedEstimateOfAr1MatchesTheAnalyticSpectrum) {
  const double dt = 0.1, a = 0.8, s = 0.5;
  const auto x = test::ar1(200000, a, s, 3);
  WelchOptions o;
  o.segment_length = 512;
  const auto w = welch_spectrum(x, dt, o);
  EXPECT_EQ(w.segments, 1 + (200000 - 512) / 256);
  // Log bins of the estimate against the same bins of the analytic C (bias of the Hann window
  // on this smooth spectrum: well below 1 %; scatter per bin: 1/√(segments × points) ≲ 2 %).
  Spectrum analytic = w;
  for (std::size_t k = 0; k < w.omega.size(); ++k) analytic.c[k] = test::ar1_spectrum(w.omega[k], dt, a, s);
  const auto binned = log_binned(w, 5);
  const auto expected = log_binned(analytic, 5);
  ASSERT_EQ(binned.omega.size(), expected.omega.size());
  for (std::size_t i = 0; i < binned.omega.size(); ++i) {
    const double tol = 4.0 / std::sqrt(0.5 * static_cast<double>(w.segments * binned.counts[i]));
    EXPECT_NEAR(binned.c[i] / expected.c[i], 1.0, tol) << "omega = " << binned.omega[i];
  }
  const double variance = s * s / (1 - a * a);
  EXPECT_NEAR(w.variance / variance, 1.0, 0.03);
  // Hann-windowed, averaged: Parseval holds only statistically.
  EXPECT_NEAR(density_sum(w) / w.variance, 1.0, 0.02);
}

TEST(WelchSpectrum, ResolutionSetsTheSegmentLength) {
  const auto x = test::ar1(1000, 0.5, 1.0, 1);
  WelchOptions o;
  o.resolution = 2 * std::numbers::pi / 20.0;  // segments of 20 time units = 200 samples
  const auto w = welch_spectrum(x, 0.1, o);
  EXPECT_NEAR(w.resolution, o.resolution, 1e-12);
  EXPECT_EQ(w.segments, 9u);  // 1 + (1000 − 200)/100
}

TEST(WelchSpectrum, BadInputIsRefusedWithTheValue) {
  const auto x = test::ar1(100, 0.5, 1.0, 1);
  auto message = [&](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  WelchOptions fine;
  fine.resolution = 2 * std::numbers::pi / 20.0;  // needs 20 time units; 100 samples × 0.1 = 10
  EXPECT_NE(message([&] { (void)welch_spectrum(x, 0.1, fine); }).find("too short for resolution"), std::string::npos);
  WelchOptions overlap;
  overlap.overlap = 1.0;
  EXPECT_NE(message([&] { (void)welch_spectrum(x, 0.1, overlap); }).find("overlap = 1"), std::string::npos);
  WelchOptions segment;
  segment.segment_length = 101;
  EXPECT_NE(message([&] { (void)welch_spectrum(x, 0.1, segment); }).find("segment length 101"), std::string::npos);
  auto with_nan = x;
  with_nan[42] = std::nan("");
  EXPECT_NE(message([&] { (void)power_spectrum(with_nan, 0.1); }).find("value 42 is nan"), std::string::npos);
  EXPECT_NE(message([&] { (void)power_spectrum(std::vector<double>(10, 1.0), 0.1); }).find("10 samples"), std::string::npos);
  EXPECT_NE(message([&] { (void)power_spectrum(x, 0.0); }).find("sample interval"), std::string::npos);
  EXPECT_EQ(parse_window("hamming"), Window::hamming);
  EXPECT_NE(message([&] { (void)parse_window("kaiser"); }).find("boxcar, hann, hamming, blackman"), std::string::npos);
}

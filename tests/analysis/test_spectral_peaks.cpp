// Peaks on constructed signals whose frequencies are known: a harmonic series, a period-2
// train, a two-frequency torus (with and without combination tones) and noise.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rheochaos/analysis/spectral_peaks.hpp"
#include "signals.hpp"

using namespace rheochaos::analysis;

namespace {

const double dt = 0.05;
const std::size_t n = 16384;  // T = 819.2: resolution 2π/T = 0.0077

Spectrum hann_periodogram(const std::vector<double>& x) { return periodogram(x, dt, Window::hann); }

}  // namespace

TEST(SpectralPeaks, HarmonicSeriesOfALimitCycle) {
  const double w = 1.7;  // not on the grid
  const auto s = hann_periodogram(test::tones(n, dt, {{w, 1.0}, {2 * w, 0.3, 0.5}, {3 * w, 0.1, 1.0}, {4 * w, 0.02, 2.0}}));
  const auto p = find_peaks(s);
  ASSERT_EQ(p.peaks.size(), 4u);
  ASSERT_TRUE(p.omega_peak && p.fundamental);
  EXPECT_NEAR(*p.omega_peak, w, 0.05 * s.resolution);  // refined well below the resolution
  EXPECT_NEAR(*p.fundamental, w, 0.05 * s.resolution);
  for (int h = 1; h <= 4; ++h) {
    EXPECT_EQ(p.peaks[h - 1].harmonic, h);
    EXPECT_NEAR(p.peaks[h - 1].omega, h * w, 0.1 * s.resolution);
  }
  EXPECT_TRUE(p.harmonic_series());
  EXPECT_TRUE(p.incommensurate_pairs.empty());
}

TEST(SpectralPeaks, PeriodTwoTrainHasItsFundamentalAtHalfTheDominantFrequency) {
  const double w = 1.9;
  const auto s = hann_periodogram(test::tones(n, dt, {{w, 1.0}, {w / 2, 0.15, 0.2}, {1.5 * w, 0.1, 0.7}, {2 * w, 0.2}}));
  const auto p = find_peaks(s);
  ASSERT_TRUE(p.omega_peak && p.fundamental);
  EXPECT_NEAR(*p.omega_peak, w, 0.05 * s.resolution);
  EXPECT_NEAR(*p.fundamental, w / 2, 0.05 * s.resolution);
  EXPECT_TRUE(p.harmonic_series());
  ASSERT_EQ(p.peaks.size(), 4u);
  EXPECT_EQ(p.peaks[1].harmonic, 2);
}

TEST(SpectralPeaks, TorusOfTwoIncommensurateFrequencies) {
  const double w1 = 1.3, w2 = w1 * std::numbers::phi;
  const auto s = hann_periodogram(test::tones(n, dt, {{w1, 1.0}, {w2, 0.6}}));
  const auto p = find_peaks(s);
  ASSERT_EQ(p.peaks.size(), 2u);
  EXPECT_FALSE(p.harmonic_series());
  ASSERT_EQ(p.incommensurate_pairs.size(), 1u);
  EXPECT_EQ(p.incommensurate_pairs[0], std::make_pair(std::size_t{0}, std::size_t{1}));
  EXPECT_TRUE(p.peaks[0].independent && p.peaks[1].independent);
}

TEST(SpectralPeaks, CombinationTonesOfATorusAreNotNewFrequencies) {
  // x = s₁ + 0.6 s₂ + 0.3 s₁ s₂ + 0.1 s₁²: lines at ω₂ ± ω₁ and 2ω₁ besides ω₁, ω₂.
  const double w1 = 1.3, w2 = w1 * std::numbers::phi;
  auto x = test::tones(n, dt, {{w1, 1.0}});
  const auto y = test::tones(n, dt, {{w2, 1.0}});
  for (std::size_t i = 0; i < n; ++i) x[i] = x[i] + 0.6 * y[i] + 0.3 * x[i] * y[i] + 0.1 * x[i] * x[i];
  const auto p = find_peaks(hann_periodogram(x));
  EXPECT_EQ(p.peaks.size(), 5u);
  EXPECT_EQ(p.incommensurate_pairs.size(), 1u);
  int independent = 0;
  for (const auto& peak : p.peaks) independent += peak.independent;
  EXPECT_EQ(independent, 2);
}

TEST(SpectralPeaks, CommensurateRatioIsNotATorus) {
  // 3:2 — both harmonics of ω/2, one of which carries no power: commensurate, no pair.
  const double w = 1.2;
  const auto p = find_peaks(hann_periodogram(test::tones(n, dt, {{w, 1.0}, {1.5 * w, 0.7}})));
  EXPECT_EQ(p.peaks.size(), 2u);
  EXPECT_TRUE(p.incommensurate_pairs.empty());
}

TEST(SpectralPeaks, AveragedNoiseHasNoPeaks) {
  WelchOptions o;
  o.segment_length = 1024;
  const auto s = welch_spectrum(test::ar1(200000, 0.9, 1.0, 4), dt, o);
  const auto p = find_peaks(s);
  EXPECT_TRUE(p.peaks.empty()) << p.peaks.size() << " peaks, first at " << (p.peaks.empty() ? 0.0 : p.peaks[0].omega);
  EXPECT_FALSE(p.omega_peak);
  // The same noise with a line added: exactly that line.
  auto x = test::ar1(200000, 0.9, 1.0, 4);
  const auto line = test::tones(x.size(), dt, {{3.0, 2.0}});  // C ≈ 20 × the noise there
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += line[i];
  const auto q = find_peaks(welch_spectrum(x, dt, o));
  ASSERT_EQ(q.peaks.size(), 1u);
  EXPECT_NEAR(*q.omega_peak, 3.0, 0.1 * welch_spectrum(x, dt, o).resolution);
}

TEST(SpectralPeaks, SinesAtOnePointSevenAndItsRootFiveMultipleAreAnIncommensuratePair) {
  // √5 = 2.2360… is 0.0139 from 9/4: a ratio test that is looser than the peaks' accuracy calls
  // it commensurate on a short series (T = 205 here, resolution 0.031).
  const double w1 = 1.7, w2 = w1 * std::sqrt(5.0);
  for (const std::size_t samples : {std::size_t{4096}, std::size_t{10000}, n, std::size_t{65536}}) {
    for (const double a2 : {0.6, 1.4}) {
      const auto s = hann_periodogram(test::tones(samples, dt, {{w1, 1.0}, {w2, a2, 0.3}}));
      const auto p = find_peaks(s);
      SCOPED_TRACE("N = " + std::to_string(samples) + ", amplitude " + std::to_string(a2));
      ASSERT_EQ(p.peaks.size(), 2u);
      EXPECT_NEAR(p.peaks[0].omega, w1, 0.05 * s.resolution);
      EXPECT_NEAR(p.peaks[1].omega, w2, 0.05 * s.resolution);
      EXPECT_FALSE(p.harmonic_series());
      ASSERT_EQ(p.incommensurate_pairs.size(), 1u);
      EXPECT_EQ(p.incommensurate_pairs[0], std::make_pair(std::size_t{0}, std::size_t{1}));
      EXPECT_TRUE(p.peaks[0].independent && p.peaks[1].independent);
    }
  }
}

TEST(SpectralPeaks, NearbyLowOrderRatiosStayCommensurate) {
  // Lines at exactly p/q ratios (q ≤ 6) on the same short series are not a torus.
  const double w = 1.7;
  for (const double ratio : {9.0 / 4.0, 11.0 / 5.0, 7.0 / 3.0, 13.0 / 6.0, 5.0 / 2.0, 4.0 / 3.0, 7.0 / 5.0}) {
    const auto s = hann_periodogram(test::tones(4096, dt, {{w, 1.0}, {ratio * w, 0.6, 0.3}}));
    const auto p = find_peaks(s);
    SCOPED_TRACE("ratio " + std::to_string(ratio));
    EXPECT_EQ(p.peaks.size(), 2u);
    EXPECT_TRUE(p.incommensurate_pairs.empty());
  }
}

// A red spectrum falls from its first non-zero frequency (a random walk: C ∝ ω⁻²). Its first bin
// towers over the median around it, but it is not a line the series resolves: no peak there (it
// was reported as the dominant "peak" of short DEM windows). A line above it is still found.
TEST(SpectralPeaks, AFallingRedSpectrumHasNoPeakAtItsLowestFrequency) {
  WelchOptions o;
  o.segment_length = 512;
  const auto walk = test::ar1(20000, 0.9999, 1.0, 7);
  const auto s = welch_spectrum(walk, dt, o);
  ASSERT_GT(s.c[1], 10 * s.c[5]);  // steeply red: the old rule's prominence test passes at bin 1
  const auto p = find_peaks(s);
  EXPECT_FALSE(p.omega_peak) << "peak at " << *p.omega_peak << ", lowest frequency " << s.omega[1];
  auto x = walk;
  const auto line = test::tones(x.size(), dt, {{6.0, 3.0}});
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += line[i];
  const auto with_line = welch_spectrum(x, dt, o);
  const auto q = find_peaks(with_line);
  ASSERT_TRUE(q.omega_peak);
  EXPECT_NEAR(*q.omega_peak, 6.0, 0.2 * with_line.resolution);
}

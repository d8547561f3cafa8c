// The profile minimiser of the simulation-based Γ fit on constructed χ² profiles in x = ln Γ:
// smooth (Brent and the Δχ² interval), scaled by χ²/dof, rugged near the minimum (the Δ/2 spike
// rule and the parabola, with its zoom), rugged without a convex trend (the scan's spacing),
// flat, at the scan's end, failing, and bad settings.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "rheochaos/fit/gamma_profile.hpp"

using namespace rheochaos::fit;

namespace {

// Deterministic noise in [−1, 1] that changes with any change of x (as a chaotic run's χ² does).
double noise(double x) {
  const auto bits = static_cast<std::uint64_t>(std::llround(x * 1e12));
  std::uint64_t h = bits * 0x9E3779B97F4A7C15ull;
  h ^= h >> 29;
  h *= 0xBF58476D1CE4E5B9ull;
  h ^= h >> 32;
  return static_cast<double>(h >> 11) * 0x1.0p-53 * 2.0 - 1.0;
}

// The round trips' scan: Γ ∈ [5·10⁻⁴, 2·10⁻³] with 5 points, spacing ln 4 / 4 ≈ 0.35 in ln Γ.
GammaProfileSettings scan() {
  GammaProfileSettings s;
  s.gamma_min = 5e-4;
  s.gamma_max = 2e-3;
  s.scan_points = 5;
  return s;
}

const double x0 = std::log(1.03e-3);  // the true minimum, off the scan's points

}  // namespace

TEST(GammaProfile, SmoothParabolaGivesBrentsMinimumAndTheUnitRiseInterval) {
  const double s = 0.05;
  const auto p = minimise_gamma_profile([&](double x) { return 0.3 + std::pow((x - x0) / s, 2); }, 2, scan());
  EXPECT_TRUE(p.converged) << p.why;
  EXPECT_FALSE(p.rugged);
  EXPECT_FALSE(p.smoothed);
  EXPECT_NEAR(p.x, x0, 1e-4);
  EXPECT_DOUBLE_EQ(p.delta_chi2, 1.0);
  EXPECT_NEAR(p.lo, x0 - s, 1e-3 * s);
  EXPECT_NEAR(p.hi, x0 + s, 1e-3 * s);
}

TEST(GammaProfile, ChiSquarePerDofAboveOneScalesTheInterval) {
  const double s = 0.05;
  const auto p = minimise_gamma_profile([&](double x) { return 10.0 + std::pow((x - x0) / s, 2); }, 2, scan());
  EXPECT_TRUE(p.converged) << p.why;
  EXPECT_NEAR(p.delta_chi2, 5.0, 1e-6);
  EXPECT_NEAR(p.hi - p.lo, 2.0 * s * std::sqrt(5.0), 1e-3 * s);
}

// A trend with O(1) noise: the parabola's vertex. The trend is a standardised difference that is
// linear near the minimum but exponential in ln Γ farther out (as a frequency ∝ 1/Γ is), so a
// parabola over the whole ±0.35 bracket — 17 half-widths, as in the chaotic round trips, whose
// errors are 2 % — has its vertex pulled; the zoomed parabolas do not.
TEST(GammaProfile, RuggedChiSquareGetsTheZoomedParabolasVertex) {
  const double s = 0.02, a = 1.0;
  const auto chi2 = [&](double x) {
    const double z = std::expm1(a * (x - x0)) / (a * s);
    return 2.0 + z * z + 1.0 * noise(x);
  };
  const auto zoomed = minimise_gamma_profile(chi2, 2, scan());
  EXPECT_TRUE(zoomed.converged) << zoomed.why;
  EXPECT_TRUE(zoomed.rugged);
  EXPECT_TRUE(zoomed.smoothed);
  EXPECT_NEAR(zoomed.x, x0, 0.3 * s) << testing::PrintToString(zoomed.warnings);
  EXPECT_NEAR(0.5 * (zoomed.hi - zoomed.lo), s, 0.3 * s);

  GammaProfileSettings wide = scan();
  wide.zoom_width = 1e9;  // never narrower than the bracket: one parabola over all of it
  const auto single = minimise_gamma_profile(chi2, 2, wide);
  EXPECT_TRUE(single.smoothed);
  EXPECT_GT(std::abs(single.x - x0), 1.0 * s) << "the constructed profile no longer shows why the zoom is needed";
}

// Noise of ±0.4 near the minimum only: neighbouring evaluations differ by up to 0.8 — more than
// Δ/2, less than Δ — and the crossings at ±s are smooth, so only the spike rule sees it.
TEST(GammaProfile, ExtremaByMoreThanHalfTheRiseMarkTheProfileRugged) {
  const double s = 0.05;
  const auto chi2 = [&](double x) {
    const double u = (x - x0) / s;
    return 0.5 + u * u + (std::abs(u) < 0.5 ? 0.4 * noise(x) : 0.0);
  };
  const auto p = minimise_gamma_profile(chi2, 2, scan());
  EXPECT_TRUE(p.rugged);
  EXPECT_TRUE(p.smoothed);
  EXPECT_NEAR(p.x, x0, 0.3 * s);
}

// Rugged, and the trend over the bracket is concave under noise of ±2 (the best scan point a
// dip): no parabola, so the interval is the scan's spacing, not a dip's width.
TEST(GammaProfile, RuggedWithoutAConvexTrendKnowsGammaOnlyToTheScansSpacing) {
  const double xs = std::log(1e-3), h = std::log(4.0) / 4.0;  // the scan's middle point and spacing
  const auto chi2 = [&](double x) {
    if (std::abs(x - xs) < 1e-9) return 5.0;
    if (x < xs - h + 1e-9) return 40.0;
    if (x > xs + h - 1e-9) return 30.0;
    return 30.0 - 25.0 * std::pow((x - xs) / h, 2) + 2.0 * noise(x);
  };
  const auto p = minimise_gamma_profile(chi2, 2, scan());
  EXPECT_TRUE(p.rugged);
  EXPECT_FALSE(p.smoothed);
  EXPECT_LE(p.lo, xs - h + 1e-12);
  EXPECT_GE(p.hi, xs + h - 1e-12);
}

TEST(GammaProfile, FlatChiSquareDoesNotDetermineGamma) {
  const auto p = minimise_gamma_profile([](double x) { return 1.0 + 0.01 * std::pow(x - x0, 2); }, 2, scan());
  EXPECT_FALSE(p.converged);
  EXPECT_NE(p.why.find("do not determine"), std::string::npos) << p.why;
}

TEST(GammaProfile, MinimumAtTheScansEndIsFlagged) {
  const auto p = minimise_gamma_profile([](double x) { return std::pow(x - std::log(1e-2), 2); }, 2, scan());
  EXPECT_TRUE(p.at_bound);
  EXPECT_FALSE(p.converged);
  EXPECT_NEAR(p.x, std::log(2e-3), 1e-12);
}

TEST(GammaProfile, FailingEverywhereIsReportedNotMinimised) {
  const auto p = minimise_gamma_profile([](double) { return std::numeric_limits<double>::infinity(); }, 2, scan());
  EXPECT_TRUE(p.failed);
  EXPECT_FALSE(p.converged);
  EXPECT_EQ(p.evaluations.size(), 5u);
}

TEST(GammaProfile, BadSettingsAreRefusedNamingTheValue) {
  GammaProfileSettings s = scan();
  s.gamma_min = 3e-3;
  try {
    (void)minimise_gamma_profile([](double) { return 0.0; }, 1, s);
    FAIL() << "accepted gamma_min > gamma_max";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gamma_min = 0.003"), std::string::npos) << e.what();
  }
  s = scan();
  s.zoom_width = 0.0;
  EXPECT_THROW((void)minimise_gamma_profile([](double) { return 0.0; }, 1, s), std::invalid_argument);
}

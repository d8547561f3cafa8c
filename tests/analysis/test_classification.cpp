// Classification of constructed series: a damped oscillator settles (stationary), a decaying
// rate jams, a limit cycle and a period-2 train are periodic with their periods, a torus from
// two incommensurate sines is quasi-periodic, Lorenz is chaotic (by the 0–1 test alone and with
// its exponent); the 0–1 test itself on regular and chaotic data.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "rheochaos/analysis/classification.hpp"
#include "rheochaos/analysis/test_systems.hpp"
#include "rheochaos/analysis/zero_one_test.hpp"

namespace {

using namespace rheochaos;
using analysis::DynamicsClass;
constexpr double pi = std::numbers::pi;

template <class F>
std::vector<double> sampled(F f, double dt, int n) {
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) x[static_cast<std::size_t>(i)] = f(i * dt);
  return x;
}

// x(t) of the Lorenz attractor every dt (classical RK4 with step dt/20, after a transient).
std::vector<double> lorenz_x(double dt, int n) {
  const auto lorenz = analysis::lorenz();
  std::vector<double> u = lorenz.initial_state, k1(3), k2(3), k3(3), k4(3), w(3);
  const double h = dt / 20;
  const auto step = [&] {
    const auto& f = lorenz.system.rhs;
    f(0, u.data(), k1.data());
    for (int i = 0; i < 3; ++i) w[i] = u[i] + 0.5 * h * k1[i];
    f(0, w.data(), k2.data());
    for (int i = 0; i < 3; ++i) w[i] = u[i] + 0.5 * h * k2[i];
    f(0, w.data(), k3.data());
    for (int i = 0; i < 3; ++i) w[i] = u[i] + h * k3[i];
    f(0, w.data(), k4.data());
    for (int i = 0; i < 3; ++i) u[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  };
  for (int i = 0; i < static_cast<int>(20 / h); ++i) step();
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 20; ++j) step();
    x.push_back(u[0]);
  }
  return x;
}

TEST(ZeroOneTest, RegularNearZeroChaoticNearOne) {
  const auto torus = sampled([](double t) { return std::sin(t) + std::sin(std::sqrt(2.0) * t); }, 0.5, 2000);
  EXPECT_LT(std::abs(analysis::zero_one_test(torus).K), 0.1);
  const auto cycle = sampled([](double t) { return std::cos(t) + 0.3 * std::cos(2 * t); }, 0.5, 2000);
  EXPECT_LT(std::abs(analysis::zero_one_test(cycle).K), 0.1);
  const auto chaos = analysis::zero_one_test(lorenz_x(0.2, 2000));
  EXPECT_GT(chaos.K, 0.9);
  EXPECT_GT(chaos.K_low, 0.8);
  EXPECT_EQ(chaos.K_c.size(), 100U);
}

TEST(ZeroOneTest, RejectsShortOrNonFiniteSeries) {
  EXPECT_THROW((void)analysis::zero_one_test(std::vector<double>(50, 1.0)), std::invalid_argument);
  auto x = sampled([](double t) { return std::sin(t); }, 0.5, 200);
  x[7] = std::nan("");
  EXPECT_THROW((void)analysis::zero_one_test(x), std::invalid_argument);
}

TEST(Classification, DampedOscillatorIsStationary) {
  const auto x = sampled([](double t) { return 0.05 + 0.01 * std::exp(-0.1 * t) * std::cos(2 * t); }, 0.05, 6000);
  EXPECT_EQ(analysis::classify(0.05, x).kind, DynamicsClass::stationary);
}

TEST(Classification, DecayToZeroRateIsJammed) {
  const auto x = sampled([](double t) { return 0.05 * std::exp(-0.2 * t); }, 0.1, 2000);
  const auto c = analysis::classify(0.1, x);
  EXPECT_EQ(c.kind, DynamicsClass::jammed);
  // The caller's spatial maximum decides when given: a flowing node somewhere is not jammed.
  EXPECT_NE(analysis::classify(0.1, x, {}, std::nullopt, 1e-3).kind, DynamicsClass::jammed);
}

// The L = 40 jammed start of data/sweep_L40 at (0.8025, 0.25): a torus-like oscillation of
// amplitude 10⁻⁶ about γ̇ = 0, dying at λ₁ = −0.0014 ± 0.0002 — significant by its error, but
// inside lambda_zero. It was "quasi-periodic"; it is a jammed state not reached yet. The same
// oscillation at constant amplitude with the same (biased) exponent stays quasi-periodic, and
// about a flowing rate the decaying one is stationary.
TEST(Classification, SlowDecayWithASignificantlyNegativeExponentIsAFixedPointNotYetReached) {
  const analysis::LyapunovEstimate slow{-0.0014, 0.0002};
  const auto oscillation = [](double t) { return std::sin(0.44 * t) + 0.5 * std::sin(0.44 * std::sqrt(2.0) * t); };
  const auto dying = sampled([&](double t) { return 2e-6 * std::exp(-0.0014 * t) * oscillation(t); }, 0.1, 8250);
  const auto jammed = analysis::classify(0.1, dying, {}, slow);
  EXPECT_EQ(jammed.kind, DynamicsClass::jammed);
  ASSERT_FALSE(jammed.notes.empty());
  EXPECT_NE(jammed.notes.front().find("not settled"), std::string::npos) << jammed.notes.front();
  // Without the exponent the series alone cannot tell a slow decay from a torus.
  EXPECT_EQ(analysis::classify(0.1, dying).kind, DynamicsClass::quasi_periodic);
  const auto steady = sampled([&](double t) { return 2e-6 * oscillation(t); }, 0.1, 8250);
  EXPECT_EQ(analysis::classify(0.1, steady, {}, slow).kind, DynamicsClass::quasi_periodic);
  const auto flowing = sampled([&](double t) { return 0.05 + 0.01 * std::exp(-0.0014 * t) * oscillation(t); }, 0.1, 8250);
  EXPECT_EQ(analysis::classify(0.1, flowing, {}, slow).kind, DynamicsClass::stationary);
  // An exponent compatible with zero leaves the dying oscillation alone.
  EXPECT_EQ(analysis::classify(0.1, dying, {}, analysis::LyapunovEstimate{-0.0014, 0.001}).kind,
            DynamicsClass::quasi_periodic);
}

TEST(Classification, LimitCycleIsPeriodicWithItsPeriod) {
  const double period = 3.4;
  const auto x = sampled([&](double t) { return 0.05 + 0.005 * std::sin(2 * pi * t / period) +
                                                0.002 * std::sin(4 * pi * t / period + 1); }, 0.05, 12000);
  const auto c = analysis::classify(0.05, x);
  EXPECT_EQ(c.kind, DynamicsClass::periodic);
  ASSERT_TRUE(c.period.has_value());
  EXPECT_NEAR(*c.period, period, 1e-3 * period);
  EXPECT_EQ(c.multiplicity, 1);
  ASSERT_TRUE(c.zero_one_K.has_value());
  EXPECT_LT(*c.zero_one_K, 0.5);
}

// Period doubling: alternating large and small maxima, one period = two returns.
TEST(Classification, PeriodTwoTrainIsPeriodicWithTheDoublePeriod) {
  const double base = 3.0;
  const auto x = sampled([&](double t) { return std::sin(2 * pi * t / base) + 0.4 * std::sin(pi * t / base); }, 0.03,
                         12000);
  const auto c = analysis::classify(0.03, x);
  EXPECT_EQ(c.kind, DynamicsClass::periodic);
  EXPECT_EQ(c.multiplicity, 2);
  ASSERT_TRUE(c.period.has_value());
  EXPECT_NEAR(*c.period, 2 * base, 1e-3 * 2 * base);
}

TEST(Classification, TorusOfIncommensurateSinesIsQuasiPeriodic) {
  const auto x = sampled([](double t) { return std::sin(t) + 0.5 * std::sin(std::sqrt(2.0) * t); }, 0.1, 20000);
  const auto c = analysis::classify(0.1, x);
  EXPECT_EQ(c.kind, DynamicsClass::quasi_periodic);
  EXPECT_FALSE(c.period.has_value());
  // With an exponent compatible with 0 it stays quasi-periodic.
  EXPECT_EQ(analysis::classify(0.1, x, {}, analysis::LyapunovEstimate{0.001, 0.002}).kind,
            DynamicsClass::quasi_periodic);
}

TEST(Classification, TorusAtOnePointSevenAndRootFiveTimesThatIsQuasiPeriodic) {
  // The pair the spectral peaks call incommensurate (test_spectral_peaks.cpp), sampled as a
  // classification samples: 20 points per shorter period over t = 500 and 2000, 60 over 500.
  const double w1 = 1.7, w2 = w1 * std::sqrt(5.0);
  for (const auto& [dt, t] : {std::pair{2 * pi / w2 / 20, 500.0}, std::pair{2 * pi / w2 / 20, 2000.0},
                              std::pair{2 * pi / w2 / 60, 500.0}}) {
    const double step = dt;
    const auto x = sampled([&](double s) { return std::sin(w1 * s) + 0.6 * std::sin(w2 * s + 0.3); }, step,
                           static_cast<int>(t / step));
    SCOPED_TRACE("dt = " + std::to_string(step) + ", t = " + std::to_string(t));
    const auto c = analysis::classify(step, x, {}, analysis::LyapunovEstimate{0.0005, 0.001});
    EXPECT_EQ(c.kind, DynamicsClass::quasi_periodic);
    EXPECT_FALSE(c.period.has_value());
  }
}

TEST(Classification, LorenzIsChaoticByTheZeroOneTestAndByItsExponent) {
  const auto x = lorenz_x(0.05, 8000);
  const auto c = analysis::classify(0.05, x);
  EXPECT_EQ(c.kind, DynamicsClass::chaotic);
  ASSERT_TRUE(c.zero_one_K.has_value());
  EXPECT_GT(*c.zero_one_K, 0.8);
  const auto with_exponent = analysis::classify(0.05, x, {}, analysis::LyapunovEstimate{0.9056, 0.01});
  EXPECT_EQ(with_exponent.kind, DynamicsClass::chaotic);
  EXPECT_TRUE(with_exponent.notes.empty());
  // A significantly negative exponent overrides: a fixed point.
  EXPECT_EQ(analysis::classify(0.05, x, {}, analysis::LyapunovEstimate{-0.2, 0.01}).kind, DynamicsClass::stationary);
}

TEST(Classification, BadInputIsRejected) {
  EXPECT_THROW((void)analysis::classify(0.1, std::vector<double>(5, 1.0)), std::invalid_argument);
  EXPECT_THROW((void)analysis::classify(0.0, std::vector<double>(100, 1.0)), std::invalid_argument);
  std::vector<double> x(100, 1.0);
  x[3] = std::nan("");
  EXPECT_THROW((void)analysis::classify(0.1, x), std::invalid_argument);
  analysis::ClassificationSettings bad_ratio;
  bad_ratio.decay_ratio = 1.0;
  EXPECT_THROW((void)analysis::classify(0.1, std::vector<double>(100, 1.0), bad_ratio), std::invalid_argument);
}

}  // namespace

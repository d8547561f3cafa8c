// Lyapunov machinery: Kaplan–Yorke dimension, settings validation, stopping rules.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/test_systems.hpp"

namespace {

using namespace rheochaos;

TEST(KaplanYorke, Definition) {
  const std::vector<double> lorenz = {0.9, 0.0, -14.6};
  EXPECT_DOUBLE_EQ(*analysis::kaplan_yorke_dimension(lorenz, 3), 2.0 + 0.9 / 14.6);
  const std::vector<double> stable = {-0.1, -2.0};
  EXPECT_DOUBLE_EQ(*analysis::kaplan_yorke_dimension(stable, 2), 0.0);
  const std::vector<double> cycle = {0.0, -1.0};
  EXPECT_DOUBLE_EQ(*analysis::kaplan_yorke_dimension(cycle, 5), 1.0);
  const std::vector<double> truncated = {1.0, 0.5};
  EXPECT_FALSE(analysis::kaplan_yorke_dimension(truncated, 10).has_value()) << "needs more exponents";
  EXPECT_DOUBLE_EQ(*analysis::kaplan_yorke_dimension(truncated, 2), 2.0) << "expanding everywhere";
}

std::string message_of(const analysis::LyapunovSettings& s, int size = 3) {
  try {
    s.validate(size, "lorenz");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LyapunovSettings, BadValuesAreNamed) {
  analysis::LyapunovSettings s;
  EXPECT_EQ(message_of(s), "");
  s.exponents = 4;
  EXPECT_EQ(message_of(s), "exponents = 4 must be between 1 and the size of system 'lorenz', 3");
  s.exponents = 0;
  EXPECT_NE(message_of(s).find("exponents = 0"), std::string::npos);
  s = {};
  s.blocks = 1;
  EXPECT_NE(message_of(s).find("blocks = 1"), std::string::npos);
  s = {};
  s.transient = 0;
  EXPECT_NE(message_of(s).find("give a transient > 0 or a qr interval"), std::string::npos);
  s.qr_interval = 0.5;
  EXPECT_EQ(message_of(s), "");
  s = {};
  s.max_time = std::nan("");
  EXPECT_NE(message_of(s).find("max time"), std::string::npos);
  s = {};
  s.max_growth = 1.0;
  EXPECT_NE(message_of(s).find("max growth = 1"), std::string::npos);
}

TEST(LyapunovRun, RejectsAWrongInitialState) {
  const auto lorenz = analysis::lorenz();
  const std::vector<double> two = {1.0, 2.0};
  EXPECT_THROW((void)analysis::lyapunov_spectrum(lorenz.system, 0.0, two, {}), std::invalid_argument);
  const std::vector<double> bad = {1.0, std::nan(""), 1.0};
  EXPECT_THROW((void)analysis::lyapunov_spectrum(lorenz.system, 0.0, bad, {}), std::invalid_argument);
}

// Stops at the first test at which every error is within the tolerance, well before max_time.
TEST(LyapunovRun, StopsAtTheRequestedTolerance) {
  const auto lorenz = analysis::lorenz();
  analysis::LyapunovSettings s;
  s.transient = 20;
  s.max_time = 5000;
  s.relative_tolerance = 0.05;
  s.absolute_tolerance = 0;
  s.integrator.rtol = 1e-6;
  s.integrator.atol = 1e-8;
  const auto r = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, s);
  EXPECT_TRUE(r.converged);
  EXPECT_FALSE(r.stopped);
  EXPECT_LT(r.t_average, 5000.0);
  EXPECT_LE(r.lambda_err[0], 0.05 * r.lambda[0]);
  EXPECT_GE(r.intervals, static_cast<long>(s.blocks) * s.min_intervals_per_block);
  EXPECT_NEAR(r.t_end, r.t_transient + r.t_average, 1e-9);
}

TEST(LyapunovRun, StopFlagEndsTheRunCleanlyWithTheEstimatesSoFar) {
  const auto lorenz = analysis::lorenz();
  analysis::LyapunovSettings s;
  s.transient = 5;
  s.qr_interval = 0.5;
  s.max_time = 1000;
  std::atomic<bool> stop{false};
  int calls = 0;
  const auto observer = [&](const analysis::LyapunovProgress& p) {
    if (!p.transient && ++calls == 10) stop = true;
  };
  const auto r = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, s, observer, &stop);
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.intervals, 10);
  EXPECT_DOUBLE_EQ(r.t_average, 5.0);
  EXPECT_TRUE(std::isfinite(r.lambda[0]));
  EXPECT_TRUE(std::isnan(r.lambda_err[0])) << "10 samples cannot fill 16 blocks";
  EXPECT_TRUE(r.lambda_err_why.has_value());
}

TEST(LyapunovRun, ReproducibleBitForBit) {
  const auto lorenz = analysis::lorenz();
  analysis::LyapunovSettings s;
  s.exponents = 2;
  s.transient = 5;
  s.max_time = 20;
  const auto a = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, s);
  const auto b = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, s);
  EXPECT_EQ(a.lambda, b.lambda);
  EXPECT_EQ(a.final_state, b.final_state);
}

}  // namespace

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "rheochaos/analysis/uniform_series.hpp"

using namespace rheochaos::analysis;

namespace {

std::string error_of(const std::vector<double>& t, const std::vector<double>& x, UniformSeriesOptions o = {}) {
  try {
    (void)make_uniform_series(t, x, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

}  // namespace

TEST(UniformSeries, UniformSamplesPassUnchanged) {
  std::vector<double> t, x;
  for (int i = 0; i < 50; ++i) {
    t.push_back(10.0 + 0.05 * i);  // round-off in t is tolerated
    x.push_back(std::sin(i));
  }
  const auto s = make_uniform_series(t, x);
  EXPECT_DOUBLE_EQ(s.t0, 10.0);
  EXPECT_NEAR(s.dt, 0.05, 1e-15);
  EXPECT_EQ(s.values, x);
  EXPECT_FALSE(s.resampled);
}

TEST(UniformSeries, NonUniformIsRefusedOrResampledLinearly) {
  std::vector<double> t{0.0, 1.0, 2.0, 2.5, 3.0, 4.0, 5.0}, x;
  for (double ti : t) x.push_back(3.0 * ti - 1.0);
  const auto message = error_of(t, x);
  EXPECT_NE(message.find("not uniformly sampled"), std::string::npos) << message;
  EXPECT_NE(message.find("t = 2.5"), std::string::npos) << message;
  UniformSeriesOptions o;
  o.non_uniform = NonUniformSampling::resample;
  const auto s = make_uniform_series(t, x, o);
  EXPECT_TRUE(s.resampled);
  EXPECT_DOUBLE_EQ(s.dt, 1.0);  // median interval
  ASSERT_EQ(s.values.size(), 6u);
  for (std::size_t i = 0; i < s.values.size(); ++i) EXPECT_NEAR(s.values[i], 3.0 * static_cast<double>(i) - 1.0, 1e-14);
}

TEST(UniformSeries, BadValuesNameTheRow) {
  EXPECT_NE(error_of({0, 1, 2}, {1, NAN, 3}).find("row 2 (t = 1): value nan is not finite"), std::string::npos);
  EXPECT_NE(error_of({0, 1, 1}, {1, 2, 3}).find("row 3: time t = 1 does not increase"), std::string::npos);
  EXPECT_NE(error_of({0, INFINITY}, {1, 2}).find("time t = inf"), std::string::npos);
  EXPECT_NE(error_of({0}, {1}).find("need at least 2"), std::string::npos);
  EXPECT_NE(error_of({0, 1}, {1}).find("2 times but 1 values"), std::string::npos);
}

TEST(UniformSeries, UniformSamplingIsTheRefusalRuleAsAYesOrNo) {
  const std::vector<double> even{0.0, 0.5, 1.0, 1.5, 2.0};
  EXPECT_TRUE(uniformly_sampled(even));
  std::vector<double> jitter = even;
  jitter[2] += 1e-9;  // 2·10⁻⁹ of the interval: round-off
  EXPECT_TRUE(uniformly_sampled(jitter));
  std::vector<double> binned{0.0, 0.2, 0.4, 1.4, 1.6};  // a gap, as in binned data
  EXPECT_FALSE(uniformly_sampled(binned));
  EXPECT_EQ(worst_interval(binned).index, 3u);  // 1.0 against the mean 0.4
  EXPECT_NEAR(worst_interval(binned).relative, 1.5, 1e-12);
  EXPECT_FALSE(uniformly_sampled(std::vector<double>{1.0}));
  EXPECT_FALSE(uniformly_sampled(std::vector<double>{0.0, 1.0, 1.0, 2.0}));
  // The same rule as make_uniform_series' refusal.
  EXPECT_THROW((void)make_uniform_series(binned, binned), std::invalid_argument);
  EXPECT_NO_THROW((void)make_uniform_series(jitter, jitter));
}

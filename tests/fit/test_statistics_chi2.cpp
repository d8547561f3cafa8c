// χ² of correlated summary statistics: the 2 × 2 formula with the estimated-inverse factor,
// a statistic without blocks entering as independent, lockstep blocks, and `correlated` off.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rheochaos/fit/statistics_chi2.hpp"

using namespace rheochaos::fit;

namespace {

double correlation(const std::vector<double>& u, const std::vector<double>& v) {
  double mu = 0, mv = 0;
  for (std::size_t i = 0; i < u.size(); ++i) mu += u[i], mv += v[i];
  mu /= static_cast<double>(u.size()), mv /= static_cast<double>(v.size());
  double uv = 0, uu = 0, vv = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    uv += (u[i] - mu) * (v[i] - mv), uu += (u[i] - mu) * (u[i] - mu), vv += (v[i] - mv) * (v[i] - mv);
  }
  return uv / std::sqrt(uu * vv);
}

}  // namespace

TEST(StatisticsChi2, TwoCorrelatedStatisticsFollowTheBivariateFormula) {
  // Data and run with the same block values: R is their sample correlation.
  const std::vector<double> u{1.0, 2.0, 0.5, 1.7, 1.1, 0.2, 1.4, 0.9}, v{2.1, 3.9, 1.4, 2.8, 2.6, 0.3, 2.2, 2.5};
  const double rho = correlation(u, v);
  ASSERT_GT(rho, 0.8);
  const double z1 = 1.2, z2 = 0.7;
  const std::vector<StatisticDifference> d{{z1, u, u}, {z2, v, v}};
  const double nu = 2.0 * (8 - 1);
  const double expected = (z1 * z1 - 2.0 * rho * z1 * z2 + z2 * z2) / (1.0 - rho * rho) * (nu - 2.0 - 1.0) / nu;
  EXPECT_NEAR(statistics_chi2(d), expected, 1e-12 * expected);
  EXPECT_DOUBLE_EQ(statistics_chi2(d, /*correlated=*/false), z1 * z1 + z2 * z2);
  // Equal pulls of positively correlated statistics are one fluctuation, not two.
  const std::vector<StatisticDifference> equal{{1.0, u, u}, {1.0, v, v}};
  EXPECT_NEAR(statistics_chi2(equal), 2.0 / (1.0 + rho) * (nu - 3.0) / nu, 1e-12);
}

TEST(StatisticsChi2, AStatisticWithoutBlocksIsIndependent) {
  const std::vector<double> u{1.0, 2.0, 0.5, 1.7}, v{2.0, 1.0, 2.5, 1.1};
  const double rho = correlation(u, v);
  const std::vector<StatisticDifference> two{{0.5, u, u}, {-1.5, v, v}};
  const std::vector<StatisticDifference> three{{0.5, u, u}, {-1.5, v, v}, {2.0, {}, {}}};
  EXPECT_NEAR(statistics_chi2(three), statistics_chi2(two) + 4.0, 1e-12);
  const double nu = 6.0;
  EXPECT_NEAR(statistics_chi2(two), (0.25 + 2.0 * rho * 0.75 + 2.25) / (1.0 - rho * rho) * (nu - 3.0) / nu, 1e-12);
}

TEST(StatisticsChi2, LockstepBlocksFallBackToIndependent) {
  const std::vector<double> u{1.0, 2.0, 0.5, 1.7}, twice{2.0, 4.0, 1.0, 3.4};
  const std::vector<StatisticDifference> d{{1.0, u, u}, {0.5, twice, twice}};
  EXPECT_DOUBLE_EQ(statistics_chi2(d), 1.25);
}

#include "rheochaos/analysis/zero_one_test.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {
namespace {

// Pearson correlation of (1, 2, …, n) with y.
double correlation_with_index(const std::vector<double>& y) {
  const auto n = static_cast<double>(y.size());
  const double mean_x = (n + 1) / 2;
  double mean_y = 0;
  for (double v : y) mean_y += v;
  mean_y /= n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double dx = static_cast<double>(i + 1) - mean_x, dy = y[i] - mean_y;
    sxy += dx * dy;
    sxx += dx * dx;
    syy += dy * dy;
  }
  if (!(syy > 0)) return 0.0;  // constant displacement: bounded
  return sxy / std::sqrt(sxx * syy);
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

void ZeroOneSettings::validate() const {
  if (frequencies < 1) throw std::invalid_argument("0-1 test frequencies = " + std::to_string(frequencies) + " must be >= 1");
  base::require_positive("0-1 test cut fraction", cut_fraction);
  if (cut_fraction > 0.5) {
    throw std::invalid_argument("0-1 test cut fraction = " + base::format_value(cut_fraction) + " must be <= 0.5");
  }
}

ZeroOneResult zero_one_test(std::span<const double> phi, const ZeroOneSettings& settings) {
  settings.validate();
  constexpr std::size_t min_samples = 100;
  if (phi.size() < min_samples) {
    throw std::invalid_argument("0-1 test: " + std::to_string(phi.size()) + " samples are fewer than " +
                                std::to_string(min_samples));
  }
  double mean = 0;
  for (double v : phi) {
    base::require_finite("0-1 test sample", v);
    mean += v;
  }
  const std::size_t n = phi.size();
  mean /= static_cast<double>(n);
  const auto cut = std::max<std::size_t>(2, static_cast<std::size_t>(settings.cut_fraction * static_cast<double>(n)));

  std::mt19937_64 random(settings.seed);
  std::uniform_real_distribution<double> frequency(std::numbers::pi / 5, 4 * std::numbers::pi / 5);
  ZeroOneResult result;
  std::vector<double> p(n + 1), q(n + 1), d(cut);
  for (int k = 0; k < settings.frequencies; ++k) {
    const double c = frequency(random);
    p[0] = q[0] = 0;
    for (std::size_t j = 1; j <= n; ++j) {
      p[j] = p[j - 1] + phi[j - 1] * std::cos(static_cast<double>(j) * c);
      q[j] = q[j - 1] + phi[j - 1] * std::sin(static_cast<double>(j) * c);
    }
    for (std::size_t lag = 1; lag <= cut; ++lag) {
      double m = 0;
      const std::size_t terms = n - lag;
      for (std::size_t j = 1; j <= terms; ++j) {
        const double dp = p[j + lag] - p[j], dq = q[j + lag] - q[j];
        m += dp * dp + dq * dq;
      }
      m /= static_cast<double>(terms);
      const double oscillation = mean * mean * (1 - std::cos(static_cast<double>(lag) * c)) / (1 - std::cos(c));
      d[lag - 1] = m - oscillation;
    }
    result.K_c.push_back(correlation_with_index(d));
  }
  result.K = quantile(result.K_c, 0.5);
  result.K_low = quantile(result.K_c, 0.25);
  result.K_high = quantile(result.K_c, 0.75);
  return result;
}

}  // namespace rheochaos::analysis

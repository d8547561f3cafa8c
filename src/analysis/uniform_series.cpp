#include "rheochaos/analysis/uniform_series.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {
namespace {

std::string row(std::size_t i) { return "row " + std::to_string(i + 1); }

}  // namespace

IntervalDeviation worst_interval(std::span<const double> t) {
  IntervalDeviation worst;
  const std::size_t n = t.size();
  if (n < 2) return worst;
  const double mean_dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    const double deviation = std::abs((t[i] - t[i - 1]) / mean_dt - 1.0);
    if (deviation > worst.relative) worst = {i, deviation};
  }
  return worst;
}

bool uniformly_sampled(std::span<const double> t, double tolerance) {
  if (t.size() < 2) return false;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) return false;
  }
  return worst_interval(t).relative <= tolerance;
}

UniformSeries make_uniform_series(std::span<const double> t, std::span<const double> x,
                                  const UniformSeriesOptions& options) {
  if (t.size() != x.size()) {
    throw std::invalid_argument("time series has " + std::to_string(t.size()) + " times but " +
                                std::to_string(x.size()) + " values");
  }
  if (t.size() < 2) throw std::invalid_argument("time series has " + std::to_string(t.size()) + " samples; need at least 2");
  base::require_non_negative("tolerance", options.tolerance);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i])) throw std::invalid_argument(row(i) + ": time t = " + base::format_value(t[i]) + " is not finite");
    if (!std::isfinite(x[i])) {
      throw std::invalid_argument(row(i) + " (t = " + base::format_value(t[i]) + "): value " + base::format_value(x[i]) +
                                  " is not finite");
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw std::invalid_argument(row(i) + ": time t = " + base::format_value(t[i]) + " does not increase (previous " +
                                  base::format_value(t[i - 1]) + ")");
    }
  }
  const std::size_t n = t.size();
  const double mean_dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
  const auto [worst, worst_deviation] = worst_interval(t);

  UniformSeries series;
  series.t0 = t[0];
  if (worst_deviation <= options.tolerance) {
    series.dt = mean_dt;
    series.values.assign(x.begin(), x.end());
    return series;
  }
  if (options.non_uniform == NonUniformSampling::refuse) {
    throw std::invalid_argument("time series is not uniformly sampled: interval " + base::format_value(t[worst] - t[worst - 1]) +
                                " before t = " + base::format_value(t[worst]) + " (" + row(worst) +
                                ") differs from the mean interval " + base::format_value(mean_dt) +
                                "; interpolate it onto a uniform grid (NonUniformSampling::resample) or pass uniform data");
  }
  std::vector<double> intervals(n - 1);
  for (std::size_t i = 1; i < n; ++i) intervals[i - 1] = t[i] - t[i - 1];
  const auto mid = intervals.begin() + static_cast<std::ptrdiff_t>(intervals.size() / 2);
  std::nth_element(intervals.begin(), mid, intervals.end());
  series.dt = *mid;
  series.resampled = true;
  const auto samples = static_cast<std::size_t>(std::floor((t[n - 1] - t[0]) / series.dt * (1.0 + 1e-12))) + 1;
  series.values.resize(samples);
  std::size_t k = 0;  // t[k] <= τ < t[k + 1]
  for (std::size_t i = 0; i < samples; ++i) {
    const double tau = std::min(t[0] + static_cast<double>(i) * series.dt, t[n - 1]);
    while (k + 2 < n && t[k + 1] <= tau) ++k;
    const double f = (tau - t[k]) / (t[k + 1] - t[k]);
    series.values[i] = x[k] + f * (x[k + 1] - x[k]);
  }
  return series;
}

}  // namespace rheochaos::analysis

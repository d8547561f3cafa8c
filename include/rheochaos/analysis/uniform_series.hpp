#pragma once
// A time series on a uniform time grid, as every spectral estimate needs, built from sampled
// (t, x) pairs with the checks that bad input deserves: finite values, increasing times, and
// uniform spacing (or an explicit resampling of non-uniform data).
#include <cstddef>
#include <span>
#include <vector>

namespace rheochaos::analysis {

struct UniformSeries {
  double t0 = 0.0;
  double dt = 0.0;  // sample interval Δt > 0
  std::vector<double> values;
  bool resampled = false;  // true if built by interpolating non-uniform samples
};

enum class NonUniformSampling {
  refuse,    // throw std::invalid_argument naming the first irregular interval
  resample,  // interpolate linearly onto t0 + iΔt, Δt = the median interval of the input
};

struct UniformSeriesOptions {
  NonUniformSampling non_uniform = NonUniformSampling::refuse;
  // Intervals within this relative deviation from the mean interval count as uniform (the
  // CSV files hold 17 significant digits, so only round-off in t itself is tolerated).
  double tolerance = 1e-6;
};

// The interval that deviates most from the mean interval (t.back() − t.front())/(n − 1): its
// index i (the interval t[i] − t[i−1]; 0 for fewer than 2 times) and relative deviation.
struct IntervalDeviation {
  std::size_t index = 0;
  double relative = 0.0;
};
[[nodiscard]] IntervalDeviation worst_interval(std::span<const double> t);

// Increasing times whose intervals all lie within `tolerance` of their mean (at least 2 times).
[[nodiscard]] bool uniformly_sampled(std::span<const double> t, double tolerance = UniformSeriesOptions{}.tolerance);

// Throws std::invalid_argument with a one-line message naming the row and the value for: sizes
// that differ, fewer than two samples, a NaN or infinite t or x, times that do not increase,
// and (with `refuse`) non-uniform intervals.
[[nodiscard]] UniformSeries make_uniform_series(std::span<const double> t, std::span<const double> x,
                                                const UniformSeriesOptions& options = {});

}  // namespace rheochaos::analysis

#pragma once
// Statistics of sampled observables, shared by PDE runs, DEM protocols and the analysis tools:
// a numerically stable running mean/variance that can be merged (so statistics survive a
// checkpoint and resume) and block averages for error bars of correlated samples.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace rheochaos::base {

// Welford's update with Chan et al.'s merge: no Σx² − n·mean² cancellation.
class RunningStatistics {
 public:
  RunningStatistics() = default;
  // Restores a state saved with count(), mean() and sum_of_squared_deviations().
  RunningStatistics(std::size_t count, double mean, double sum_of_squared_deviations);

  void add(double x);
  void merge(const RunningStatistics& other);

  [[nodiscard]] std::size_t count() const { return count_; }
  // NaN when empty.
  [[nodiscard]] double mean() const;
  // Population variance (divides by n); NaN when empty.
  [[nodiscard]] double variance() const;
  // Sample variance (divides by n − 1); NaN for fewer than two samples.
  [[nodiscard]] double sample_variance() const;
  [[nodiscard]] double standard_deviation() const;  // population
  [[nodiscard]] double sum_of_squared_deviations() const { return m2_; }

 private:
  std::size_t count_ = 0;
  double mean_ = 0.0;
  double m2_ = 0.0;
};

// Mean of correlated samples with the error from `blocks` consecutive blocks of equal length:
// error = (sample standard deviation of the block means)/√blocks. The remainder (fewer than
// `blocks` samples) at the end is left out of the blocks but not out of the mean.
struct BlockAverage {
  double mean = 0.0;   // of all samples (NaN if there are none)
  double error = 0.0;  // NaN when it cannot be estimated; then `why` says so
  std::size_t blocks = 0;
  std::size_t samples = 0;
  std::vector<double> block_means;  // one per block (empty when error is NaN)
  std::optional<std::string> why;  // e.g. "3 samples are fewer than the 10 blocks"
};
[[nodiscard]] BlockAverage block_average(std::span<const double> samples, std::size_t blocks);

}  // namespace rheochaos::base

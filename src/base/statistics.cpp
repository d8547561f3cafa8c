#include "rheochaos/base/statistics.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace rheochaos::base {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

RunningStatistics::RunningStatistics(std::size_t count, double mean, double sum_of_squared_deviations)
    : count_(count), mean_(count > 0 ? mean : 0.0), m2_(count > 0 ? sum_of_squared_deviations : 0.0) {}

void RunningStatistics::add(double x) {
  ++count_;
  const double delta = x - mean_;
  mean_ += delta / static_cast<double>(count_);
  m2_ += delta * (x - mean_);
}

void RunningStatistics::merge(const RunningStatistics& other) {
  if (other.count_ == 0) return;
  if (count_ == 0) {
    *this = other;
    return;
  }
  const double n1 = static_cast<double>(count_), n2 = static_cast<double>(other.count_);
  const double n = n1 + n2;
  const double delta = other.mean_ - mean_;
  mean_ += delta * n2 / n;
  m2_ += other.m2_ + delta * delta * n1 * n2 / n;
  count_ += other.count_;
}

double RunningStatistics::mean() const { return count_ > 0 ? mean_ : nan; }

double RunningStatistics::variance() const {
  return count_ > 0 ? m2_ / static_cast<double>(count_) : nan;
}

double RunningStatistics::sample_variance() const {
  return count_ > 1 ? m2_ / static_cast<double>(count_ - 1) : nan;
}

double RunningStatistics::standard_deviation() const { return std::sqrt(variance()); }

BlockAverage block_average(std::span<const double> samples, std::size_t blocks) {
  BlockAverage out;
  out.samples = samples.size();
  RunningStatistics all;
  for (double x : samples) all.add(x);
  out.mean = all.mean();
  out.error = nan;
  if (samples.empty()) {
    out.why = "no samples";
    return out;
  }
  if (blocks < 2) {
    out.why = "an error needs at least 2 blocks, " + std::to_string(blocks) + " requested";
    return out;
  }
  if (samples.size() < blocks) {
    out.why = std::to_string(samples.size()) + " samples are fewer than the " + std::to_string(blocks) +
              " blocks";
    return out;
  }
  const std::size_t per = samples.size() / blocks;
  RunningStatistics means;
  for (std::size_t b = 0; b < blocks; ++b) {
    RunningStatistics block;
    for (std::size_t k = 0; k < per; ++k) block.add(samples[b * per + k]);
    means.add(block.mean());
    out.block_means.push_back(block.mean());
  }
  out.blocks = blocks;
  out.error = std::sqrt(means.sample_variance() / static_cast<double>(blocks));
  return out;
}

}  // namespace rheochaos::base

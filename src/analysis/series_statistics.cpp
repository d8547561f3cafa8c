#include "rheochaos/analysis/series_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "rheochaos/base/statistics.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {

SeriesStatistics series_statistics(std::span<const double> x, double dt, const SeriesStatisticsSettings& settings) {
  if (settings.blocks < 2 || settings.frequency_blocks < 2) {
    throw std::invalid_argument("series statistics: blocks = " + std::to_string(settings.blocks) + ", frequency blocks = " +
                                std::to_string(settings.frequency_blocks) + " (need at least 2 each for an error)");
  }
  base::require_positive("sample interval", dt);
  const std::size_t n = x.size();
  const std::size_t needed = std::max(settings.blocks, settings.frequency_blocks * minimum_spectrum_samples);
  if (n < needed) {
    throw std::invalid_argument("series statistics: " + std::to_string(n) + " samples (need at least " +
                                std::to_string(needed) + " for " + std::to_string(settings.frequency_blocks) +
                                " spectral blocks of " + std::to_string(minimum_spectrum_samples) + ")");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i])) throw std::invalid_argument("series statistics: sample " + std::to_string(i + 1) + " = " + base::format_value(x[i]) + " is not finite");
  }
  SeriesStatistics s;
  s.samples = n;
  const base::BlockAverage mean = base::block_average(x, settings.blocks);
  s.mean = mean.mean;
  s.mean_err = mean.error;
  std::vector<double> squares(n);
  for (std::size_t i = 0; i < n; ++i) squares[i] = (x[i] - s.mean) * (x[i] - s.mean);
  const base::BlockAverage variance = base::block_average(squares, settings.blocks);
  s.std = std::sqrt(variance.mean);
  s.std_err = s.std > 0.0 ? variance.error / (2.0 * s.std) : 0.0;
  s.block_mean = mean.block_means;
  for (double v : variance.block_means) s.block_std.push_back(s.std > 0.0 ? s.std + (v - variance.mean) / (2.0 * s.std) : 0.0);
  const std::size_t length = n / settings.blocks;  // as base::block_average cuts them

  const SpectrumReport whole = analyse_spectrum(x, dt, settings.spectrum);
  s.sampling_warning = whole.sampling.warning;
  if (whole.stationary) return s;
  const auto block_error = [](const base::RunningStatistics& values) {
    return std::sqrt(values.sample_variance() / static_cast<double>(values.count()));
  };
  s.omega_centroid = spectral_centroid(whole.spectrum);
  if (length >= minimum_spectrum_samples) {
    base::RunningStatistics centroids;
    for (std::size_t b = 0; b < settings.blocks; ++b) {
      const SpectrumReport part = analyse_spectrum(x.subspan(b * length, length), dt, settings.spectrum);
      if (part.stationary) break;
      s.block_centroid.push_back(spectral_centroid(part.spectrum));
      centroids.add(s.block_centroid.back());
    }
    if (centroids.count() == settings.blocks) {
      s.omega_centroid_err = block_error(centroids);
    } else {
      s.block_centroid.clear();
    }
  }

  if (!whole.peaks.omega_peak) return s;
  s.omega = whole.peaks.omega_peak;
  s.samples_per_period = 2.0 * std::numbers::pi / (*s.omega * dt);
  const std::size_t per = n / settings.frequency_blocks;
  base::RunningStatistics peaks;
  for (std::size_t b = 0; b < settings.frequency_blocks; ++b) {
    const SpectrumReport part = analyse_spectrum(x.subspan(b * per, per), dt, settings.spectrum);
    if (part.stationary || part.peaks.peaks.empty()) return s;  // omega_err stays NaN
    // The block's peak nearest the whole series' (not its largest: that may be a harmonic);
    // farther than the block's resolution, the block does not show it (a noise maximum of the
    // raw periodogram, found anywhere).
    double nearest = part.peaks.peaks.front().omega;
    for (const Peak& p : part.peaks.peaks) {
      if (std::abs(p.omega - *s.omega) < std::abs(nearest - *s.omega)) nearest = p.omega;
    }
    if (std::abs(nearest - *s.omega) > part.spectrum.resolution) return s;
    peaks.add(nearest);
  }
  s.omega_err = std::max(block_error(peaks), settings.frequency_accuracy * whole.spectrum.resolution);
  return s;
}

}  // namespace rheochaos::analysis

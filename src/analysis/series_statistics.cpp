#include "rheochaos/analysis/series_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "rheochaos/analysis/sampling.hpp"
#include "rheochaos/base/statistics.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {
namespace {

double band_top(const SeriesStatisticsSettings& settings) {
  return settings.omega_max > 0.0 ? settings.omega_max : std::numeric_limits<double>::infinity();
}

bool in_band(double omega, const SeriesStatisticsSettings& settings) {
  return omega >= settings.omega_min && omega <= band_top(settings);
}

std::optional<double> largest_peak_in_band(const PeakAnalysis& analysis, const SeriesStatisticsSettings& settings) {
  const Peak* largest = nullptr;
  for (const Peak& p : analysis.peaks) {
    if (in_band(p.omega, settings) && (!largest || p.c > largest->c)) largest = &p;
  }
  if (!largest) return std::nullopt;
  return largest->omega;
}

void validate_band(const SeriesStatisticsSettings& settings) {
  if (!std::isfinite(settings.omega_min) || settings.omega_min < 0.0) {
    throw std::invalid_argument("series statistics: band's omega_min = " + base::format_value(settings.omega_min) +
                                " (need a finite value >= 0)");
  }
  if (!std::isfinite(settings.omega_max) || settings.omega_max < 0.0) {
    throw std::invalid_argument("series statistics: band's omega_max = " + base::format_value(settings.omega_max) +
                                " (need a finite value >= 0; 0: up to the Nyquist frequency)");
  }
  if (settings.omega_max > 0.0 && settings.omega_max <= settings.omega_min) {
    throw std::invalid_argument("series statistics: band's omega_max = " + base::format_value(settings.omega_max) +
                                " is not above omega_min = " + base::format_value(settings.omega_min));
  }
}

}  // namespace

SeriesStatistics series_statistics(std::span<const double> x, double dt, const SeriesStatisticsSettings& settings) {
  if (settings.blocks < 2 || settings.frequency_blocks < 2) {
    throw std::invalid_argument("series statistics: blocks = " + std::to_string(settings.blocks) + ", frequency blocks = " +
                                std::to_string(settings.frequency_blocks) + " (need at least 2 each for an error)");
  }
  base::require_positive("sample interval", dt);
  validate_band(settings);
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
  const double top = band_top(settings);
  s.omega_centroid = spectral_centroid(whole.spectrum, settings.omega_min, top);
  if (length >= minimum_spectrum_samples) {
    base::RunningStatistics centroids;
    for (std::size_t b = 0; b < settings.blocks; ++b) {
      const SpectrumReport part = analyse_spectrum(x.subspan(b * length, length), dt, settings.spectrum);
      if (part.stationary) break;
      const double centroid = spectral_centroid(part.spectrum, settings.omega_min, top);
      if (!std::isfinite(centroid)) break;  // no power of the block in the band
      s.block_centroid.push_back(centroid);
      centroids.add(s.block_centroid.back());
    }
    if (centroids.count() == settings.blocks) {
      s.omega_centroid_err = block_error(centroids);
    } else {
      s.block_centroid.clear();
    }
  }

  s.omega = largest_peak_in_band(whole.peaks, settings);
  if (settings.omega_min > 0.0 || settings.omega_max > 0.0) {
    // The sampling check judges the frequency that is used: the band's peak, not the whole
    // spectrum's (which may be noise outside the band). Its aliasing test stays the spectrum's.
    PeakAnalysis banded = whole.peaks;
    banded.omega_peak = s.omega;
    s.sampling_warning = check_sampling(whole.spectrum, banded, settings.spectrum.samples_per_period).warning;
  }
  if (!s.omega) return s;
  s.samples_per_period = 2.0 * std::numbers::pi / (*s.omega * dt);
  const std::size_t per = n / settings.frequency_blocks;
  base::RunningStatistics peaks;
  for (std::size_t b = 0; b < settings.frequency_blocks; ++b) {
    const SpectrumReport part = analyse_spectrum(x.subspan(b * per, per), dt, settings.spectrum);
    if (part.stationary) return s;  // omega_err stays NaN
    // The block's peak nearest the whole series' (not its largest: that may be a harmonic);
    // farther than the block's resolution, the block does not show it (a noise maximum of the
    // raw periodogram, found anywhere).
    std::optional<double> nearest;
    for (const Peak& p : part.peaks.peaks) {
      if (!nearest || std::abs(p.omega - *s.omega) < std::abs(*nearest - *s.omega)) nearest = p.omega;
    }
    if (!nearest || std::abs(*nearest - *s.omega) > part.spectrum.resolution) return s;
    peaks.add(*nearest);
  }
  s.omega_err = std::max(block_error(peaks), settings.frequency_accuracy * whole.spectrum.resolution);
  return s;
}

}  // namespace rheochaos::analysis

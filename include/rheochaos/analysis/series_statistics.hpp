#pragma once
// The summary statistics of one uniformly sampled series that a fit compares with a model run
// — mean, standard deviation and dominant angular frequency — each with a batch-means error:
// the series is cut into consecutive blocks of equal length, the statistic is computed on each,
// and its error is (standard deviation of the block values)/√blocks. That is the error of the
// mean for correlated samples (base::block_average); for the standard deviation it is the
// block-average error of the squared deviations, δs = δ(s²)/(2s); for the frequency, the
// spread of the blocks' peak frequencies over √blocks, but at least `frequency_accuracy` × the
// whole series' resolution 2π/T: the refined peak of a windowed line is good to a few
// hundredths of a resolution (spectral_peaks.hpp), and for a periodic series every block has
// the same bias, so their spread alone underestimates the error (two phases of one periodic
// orbit, 57 periods at Δt = 0.1: frequencies 0.0024 resolutions apart, block error 0.0003).
// The spectral centroid (analysis::spectral_centroid of the same estimate) is the continuous
// alternative to the peak. An integral over the spectrum, it needs no resolution, so its error
// comes from the mean's blocks (with the peak's 4 the error itself would scatter by ~40 %).
// The block values of mean, std and centroid are kept: the three are strongly correlated (in a
// chaotic run of the model, +0.78 for mean and std, −0.61 for std and centroid), and a fit that
// treats them as independent counts the same information twice.
// Both frequencies can be confined to a band [omega_min, omega_max]: the peak is then the
// largest within it and the centroid the centroid of the band's power. Particle data need it,
// since a DEM run's strain rate has broad-band noise up to the collision frequencies. That
// noise sets the centroid of the whole spectrum and often the largest maximum too, while the
// oscillation that the model describes lies decades below (a large-cell DEM run: noise
// centroid near 0.1, oscillation at 3·10⁻³ in particle units).
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rheochaos/analysis/spectrum_report.hpp"

namespace rheochaos::analysis {

struct SeriesStatisticsSettings {
  std::size_t blocks = 8;            // for the mean and the standard deviation (≥ 2)
  std::size_t frequency_blocks = 4;  // for the frequency (≥ 2; each ≥ minimum_spectrum_samples)
  SpectrumSettings spectrum;         // the estimate whose largest peak is the dominant frequency
  double frequency_accuracy = 0.02;  // the frequency's error floor, in resolutions 2π/T
  // The band of both frequency statistics (angular frequency, the series' time units);
  // omega_max = 0: up to the Nyquist frequency.
  double omega_min = 0.0, omega_max = 0.0;
};

struct SeriesStatistics {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double mean = nan, mean_err = nan;
  double std = nan, std_err = nan;  // population standard deviation about the mean
  // The largest peak of the whole series' spectrum within the band (nullopt: none, e.g. steady
  // or broad-band);
  // omega_err is NaN where a block has no peak within its resolution 2π/T_block of omega (the
  // raw periodogram of noise has maxima anywhere: such a peak is not the signal's).
  std::optional<double> omega;
  double omega_err = nan;
  // The mean angular frequency of the fluctuations' power within the band (NaN: a stationary
  // series, or no power in the band); its
  // error is NaN where a block is stationary or shorter than minimum_spectrum_samples.
  double omega_centroid = nan, omega_centroid_err = nan;
  // Each block's value (`blocks` of them): the mean, the standard deviation linearised about the
  // whole series' (s + (⟨(x − mean)²⟩_block − s²)/(2s), whose spread gives std_err), and the
  // centroid (empty where omega_centroid_err is NaN).
  std::vector<double> block_mean, block_std, block_centroid;
  double samples_per_period = std::numeric_limits<double>::infinity();  // 2π/(ω Δt)
  std::optional<std::string> sampling_warning;  // analysis::check_sampling's, if any
  std::size_t samples = 0;
};

// Throws std::invalid_argument (naming the value) for fewer than 2 blocks, a series shorter
// than frequency_blocks × minimum_spectrum_samples or blocks samples, a non-finite value or
// dt ≤ 0, and for a band with omega_min < 0, omega_max < 0, a non-finite edge or
// 0 < omega_max ≤ omega_min.
[[nodiscard]] SeriesStatistics series_statistics(std::span<const double> x, double dt,
                                                 const SeriesStatisticsSettings& settings = {});

}  // namespace rheochaos::analysis

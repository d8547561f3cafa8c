#pragma once
// Everything `rheochaos spectrum` reports about one uniformly sampled series, computed in one
// call: the chosen spectral estimate, its peaks, the power-law background and the sampling
// check. Plain data, so a CLI, a sweep or Python can print or serialise it.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rheochaos/analysis/background_fit.hpp"
#include "rheochaos/analysis/power_spectrum.hpp"
#include "rheochaos/analysis/sampling.hpp"
#include "rheochaos/analysis/spectral_peaks.hpp"

namespace rheochaos::analysis {

enum class SpectrumMethod {
  periodogram,      // one segment of all samples, with WelchOptions' window and detrending:
                    // the full resolution 2π/T, for the line spectra of deterministic runs
  welch,            // averaged, windowed segments (WelchOptions): smooth, lower resolution,
                    // for noisy data (a raw periodogram of noise has spurious local maxima)
  autocorrelation,  // the paper's definition: Fourier transform of the autocorrelation
};
[[nodiscard]] std::string_view to_string(SpectrumMethod method);
[[nodiscard]] SpectrumMethod parse_spectrum_method(std::string_view name);

// Where a series came from, as reports and files name it.
struct SeriesSource {
  std::string file;    // empty: not from a file
  std::string column;  // the analysed column
};

struct SpectrumSettings {
  SpectrumMethod method = SpectrumMethod::periodogram;
  // Window, detrending (all methods but autocorrelation), segments and averaging (welch);
  // a resolution set here is checked against the series' duration for every method.
  WelchOptions welch;
  PeakOptions peaks;
  BackgroundFitOptions background;
  double samples_per_period = recommended_samples_per_period;
  // A series whose standard deviation is below this × |mean| is constant to round-off (a
  // stationary state): its spectrum is reported, but no peaks and no background.
  double stationary_tolerance = 1e-8;
};

struct SpectrumReport {
  double mean = 0.0;
  double standard_deviation = 0.0;
  bool stationary = false;  // fluctuations at round-off level only
  Spectrum spectrum;
  PeakAnalysis peaks;
  std::optional<PowerLawFit> background;  // with the peaks left out
  std::string background_note;            // why there is no background fit, if there is none
  SamplingCheck sampling;
};

// Throws std::invalid_argument (naming the value) for series the estimate cannot take.
[[nodiscard]] SpectrumReport analyse_spectrum(std::span<const double> x, double dt, const SpectrumSettings& settings = {});

}  // namespace rheochaos::analysis

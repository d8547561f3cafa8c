#pragma once
// Power spectra of a uniformly sampled, real time series x_i = x(iΔt), i = 0 … N−1.
//
// Conventions (notes/spectra.md has the derivations):
//   fluctuations   δx_i = x_i − mean (or the detrended x, for Welch's method);
//   autocorrelation  C(τ_k) = (1/N) Σ_{i=0}^{N−1−k} δx_i δx_{i+k}, τ_k = kΔt   (biased estimate);
//   C(ω)  = Δt Σ_{k=−(N−1)}^{N−1} C(τ_k) e^{−iωτ_k} — the paper's "power spectrum C(ω), the
//           Fourier transform of the strain-rate auto-correlation function"; two-sided, in units
//           of x²·time, C(−ω) = C(ω), and (1/2π)∫_{−π/Δt}^{π/Δt} C(ω) dω = C(0) = variance;
//   density(ω) = the one-sided spectral density per unit angular frequency: C(ω)/π, halved at
//           ω = 0 and at the Nyquist frequency π/Δt, so that Σ_j density_j Δω = variance
//           exactly (Parseval) on the grid of `power_spectrum` and of a boxcar periodogram.
//   scipy.signal.welch/periodogram(x, fs = 1/Δt, scaling = 'density') return, at f = ω/2π,
//           Pxx = 2π·density (tests/analysis compare the two on the same data).
// Angular frequencies throughout: ω = 2πf.
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace rheochaos::analysis {

struct Spectrum {
  std::vector<double> omega;    // ω_j = j Δω, from 0 up to at most the Nyquist frequency π/Δt
  std::vector<double> c;        // C(ω_j), the paper's normalisation (see above)
  std::vector<double> density;  // one-sided: Σ density_j Δω = variance (exactly for the raw ones)
  double domega = 0.0;          // grid spacing Δω
  double resolution = 0.0;      // 2π / (length of one segment in time): peaks closer are merged
  double sample_interval = 0.0; // Δt
  double variance = 0.0;        // population variance of the input about its mean
  std::size_t samples = 0;      // N
  std::size_t segments = 1;     // averaged segments (1 for the raw estimates)
};

// The smallest series any spectrum accepts.
inline constexpr std::size_t minimum_spectrum_samples = 16;

// Biased autocorrelation C(τ_k), k = 0 … N−1, of the fluctuations about the mean, by FFT
// (zero-padded, so it is the linear, not the circular, correlation). C(τ_0) is the variance.
[[nodiscard]] std::vector<double> autocorrelation(std::span<const double> x);

// C(ω) as the paper defines it: the Fourier transform of the autocorrelation above, on the grid
// ω_j = πj/(NΔt), j = 0 … N (twice as fine as the periodogram's, which it equals at even j), via
// a DCT-I of the autocorrelation. resolution = 2π/(NΔt). Throws std::invalid_argument if
// N < minimum_spectrum_samples, Δt is not positive, or a value is not finite.
[[nodiscard]] Spectrum power_spectrum(std::span<const double> x, double dt);

enum class Window { boxcar, hann, hamming, blackman };  // scipy's periodic (DFT-even) windows
enum class Detrend { none, constant, linear };          // per segment, as scipy.signal.detrend
enum class Averaging { mean, median };                  // median: divided by scipy's bias factor

struct WelchOptions {
  // Samples per segment; 0 = chosen: from `resolution` if that is set, else N/4 (at least
  // minimum_spectrum_samples, at most N).
  std::size_t segment_length = 0;
  // Requested resolution 2π/(segment duration) in angular frequency; 0 = none. A series shorter
  // than 2π/(resolution) is refused (std::invalid_argument).
  double resolution = 0.0;
  double overlap = 0.5;  // fraction of a segment shared with the next, in [0, 1)
  Window window = Window::hann;
  Detrend detrend = Detrend::constant;
  Averaging averaging = Averaging::mean;
};

// Welch's estimate: the average of the windowed periodograms of overlapping segments,
// C_k = Δt |Σ_i w_i δx_i e^{−2πiik/m}|² / Σ_i w_i², on ω_k = 2πk/(mΔt), k = 0 … ⌊m/2⌋ — the
// numbers of scipy.signal.welch (segments that do not fit at the end are dropped, as there).
// With one segment of N samples and the boxcar window it is the periodogram, and equals
// power_spectrum at even grid points. Throws std::invalid_argument naming the offending value.
[[nodiscard]] Spectrum welch_spectrum(std::span<const double> x, double dt, const WelchOptions& options = {});

// The periodogram: Welch's estimate with one segment of all N samples.
[[nodiscard]] Spectrum periodogram(std::span<const double> x, double dt, Window window = Window::boxcar,
                                   Detrend detrend = Detrend::constant);

// The spectrum's centroid Σ_{j≥1} ω_j density_j / Σ_{j≥1} density_j, the mean angular frequency
// of the fluctuations' power (the mean, j = 0, left out). Unlike the largest peak it moves
// continuously with the spectrum, so a statistic of chaotic runs built on it does not jump
// between spectral maxima. NaN for a spectrum without power above ω = 0.
[[nodiscard]] double spectral_centroid(const Spectrum& spectrum);
// The same over the bins with omega_min ≤ ω_j ≤ omega_max (and j ≥ 1); NaN for no power there.
[[nodiscard]] double spectral_centroid(const Spectrum& spectrum, double omega_min, double omega_max);

[[nodiscard]] std::string_view to_string(Window window);
[[nodiscard]] std::string_view to_string(Detrend detrend);
[[nodiscard]] std::string_view to_string(Averaging averaging);
// Inverse of to_string; throws std::invalid_argument listing the choices.
[[nodiscard]] Window parse_window(std::string_view name);
[[nodiscard]] Detrend parse_detrend(std::string_view name);
[[nodiscard]] Averaging parse_averaging(std::string_view name);

}  // namespace rheochaos::analysis

#include "rheochaos/analysis/power_spectrum.hpp"

#include <algorithm>
#include <complex>
#include <limits>
#include <numbers>

#include "rheochaos/numerics/fft.hpp"
#include "series_checks.hpp"

namespace rheochaos::analysis {
namespace {

// Smallest n ≥ minimum with no prime factor above 5 (fast FFTW sizes).
std::size_t fast_fft_size(std::size_t minimum) {
  for (std::size_t n = std::max<std::size_t>(minimum, 1);; ++n) {
    std::size_t m = n;
    for (std::size_t p : {2u, 3u, 5u}) {
      while (m % p == 0) m /= p;
    }
    if (m == 1) return n;
  }
}

}  // namespace

std::vector<double> autocorrelation(std::span<const double> x) {
  const std::size_t n = x.size();
  if (n == 0) return {};
  const double mean = detail::mean_of(x);
  // Zero padding to ≥ 2N − 1 turns the FFT's circular correlation into the linear one.
  const std::size_t m = fast_fft_size(2 * n);
  numerics::RealFft fft(m);
  std::vector<double> padded(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) padded[i] = x[i] - mean;
  std::vector<std::complex<double>> spectrum(fft.spectrum_size());
  fft.forward(padded, spectrum);
  for (auto& value : spectrum) value = std::norm(value);
  fft.inverse(spectrum, padded);
  std::vector<double> c(n);
  const double scale = 1.0 / (static_cast<double>(m) * static_cast<double>(n));
  for (std::size_t k = 0; k < n; ++k) c[k] = padded[k] * scale;
  return c;
}

Spectrum power_spectrum(std::span<const double> x, double dt) {
  detail::require_spectrum_input(x, dt);
  const std::size_t n = x.size();
  // C(ω_j) = Δt [c_0 + 2 Σ_{k=1}^{N−1} c_k cos(πjk/N)] is the DCT-I of (c_0 … c_{N−1}, 0).
  auto c = autocorrelation(x);
  c.push_back(0.0);
  numerics::DctI dct(n + 1);
  Spectrum s;
  s.c.resize(n + 1);
  dct.transform(c, s.c);
  for (double& value : s.c) value = std::max(value * dt, 0.0);  // ≥ 0 exactly; drop round-off
  s.domega = std::numbers::pi / (static_cast<double>(n) * dt);
  s.omega.resize(n + 1);
  for (std::size_t j = 0; j <= n; ++j) s.omega[j] = static_cast<double>(j) * s.domega;
  s.resolution = 2.0 * s.domega;
  s.sample_interval = dt;
  s.variance = detail::variance_of(x);
  s.samples = n;
  s.segments = 1;
  detail::fill_density(s, /*ends_on_nyquist=*/true);
  return s;
}

double spectral_centroid(const Spectrum& spectrum) {
  return spectral_centroid(spectrum, 0.0, std::numeric_limits<double>::infinity());
}

double spectral_centroid(const Spectrum& spectrum, double omega_min, double omega_max) {
  double moment = 0.0, power = 0.0;
  for (std::size_t j = 1; j < spectrum.density.size(); ++j) {
    if (spectrum.omega[j] < omega_min || spectrum.omega[j] > omega_max) continue;
    moment += spectrum.omega[j] * spectrum.density[j];
    power += spectrum.density[j];
  }
  return power > 0.0 ? moment / power : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace rheochaos::analysis

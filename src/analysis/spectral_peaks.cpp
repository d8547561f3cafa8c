#include "rheochaos/analysis/spectral_peaks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {
namespace {

double local_background(const std::vector<double>& c, std::size_t j, std::vector<double>& scratch) {
  const auto half = std::clamp<std::size_t>(static_cast<std::size_t>(std::lround(0.3 * static_cast<double>(j))), 8, 64);
  const std::size_t lo = j > half ? j - half : 1;
  const std::size_t hi = std::min(c.size() - 1, j + half);
  scratch.assign(c.begin() + static_cast<std::ptrdiff_t>(lo), c.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
  const auto mid = scratch.begin() + static_cast<std::ptrdiff_t>(scratch.size() / 2);
  std::nth_element(scratch.begin(), mid, scratch.end());
  return *mid;
}

// Vertex of the parabola through log C at j − 1, j, j + 1 (the spectrum of a windowed line is
// close to a Gaussian there, whose logarithm is a parabola).
double refined_omega(const Spectrum& s, std::size_t j) {
  const double l = s.c[j - 1], m = s.c[j], r = s.c[j + 1];
  if (!(l > 0 && m > 0 && r > 0)) return s.omega[j];
  const double a = std::log(l), b = std::log(m), d = std::log(r);
  const double curvature = a - 2.0 * b + d;
  if (!(curvature < 0)) return s.omega[j];
  const double shift = std::clamp(0.5 * (a - d) / curvature, -0.5, 0.5);
  return s.omega[j] + shift * s.domega;
}

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

// ω ≈ p/q ω_base with q ≤ max_denominator (both frequencies uncertain by tol/2).
bool commensurate(double omega, double base_omega, int max_denominator, double tol) {
  for (int q = 1; q <= max_denominator; ++q) {
    const double p = std::round(q * omega / base_omega);
    if (p >= 1 && std::abs(q * omega - p * base_omega) <= 0.5 * (p + q) * tol) return true;
  }
  return false;
}

}  // namespace

bool PeakAnalysis::harmonic_series() const {
  return fundamental.has_value() && !peaks.empty() &&
         std::all_of(peaks.begin(), peaks.end(), [](const Peak& p) { return p.harmonic >= 1; });
}

PeakAnalysis find_peaks(const Spectrum& s, const PeakOptions& o) {
  base::require_positive("peak prominence", o.min_prominence);
  base::require_non_negative("peak relative power", o.min_relative_power);
  base::require_positive("peak tolerance", o.tolerance);
  base::require_positive("peak ratio tolerance", o.ratio_tolerance);
  if (o.max_denominator < 1 || o.max_subharmonic < 1) {
    throw std::invalid_argument("peak max_denominator and max_subharmonic must be >= 1");
  }
  PeakAnalysis result;
  const auto& c = s.c;
  if (c.size() < 4 || s.omega.size() != c.size()) return result;
  const double largest = *std::max_element(c.begin() + 1, c.end());
  if (!(largest > 0)) return result;

  std::vector<double> scratch;
  // From the second non-zero frequency: the first bin's left neighbour is the detrended mean's
  // (≈ 0), so any spectrum falling from it — red noise, a drift, a period longer than the
  // window — would "peak" there, at a frequency the series does not resolve.
  for (std::size_t j = 2; j + 1 < c.size(); ++j) {
    if (!(c[j] > c[j - 1] && c[j] >= c[j + 1])) continue;
    if (c[j] < o.min_relative_power * largest) continue;
    const double background = local_background(c, j, scratch);
    const double prominence = background > 0 ? c[j] / background : HUGE_VAL;
    if (prominence < o.min_prominence) continue;
    result.peaks.push_back({refined_omega(s, j), c[j], prominence, 0, false});
  }
  if (result.peaks.empty()) return result;
  std::sort(result.peaks.begin(), result.peaks.end(), [](const Peak& a, const Peak& b) { return a.c > b.c; });
  if (result.peaks.size() > o.max_peaks) result.peaks.resize(o.max_peaks);
  std::sort(result.peaks.begin(), result.peaks.end(), [](const Peak& a, const Peak& b) { return a.omega < b.omega; });

  auto& peaks = result.peaks;
  const auto dominant = static_cast<std::size_t>(
      std::max_element(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.c < b.c; }) - peaks.begin());
  result.omega_peak = peaks[dominant].omega;
  const double tol = o.tolerance * s.resolution;
  const double ratio_tol = o.ratio_tolerance * s.resolution;

  // The fundamental: the lowest ω_d/n (n ≤ max_subharmonic) at which there is a peak.
  std::size_t fundamental = dominant;
  for (int n = o.max_subharmonic; n >= 2; --n) {
    const double target = peaks[dominant].omega / n;
    const auto hit = std::find_if(peaks.begin(), peaks.end(), [&](const Peak& p) { return near(p.omega, target, tol); });
    if (hit != peaks.end()) {
      fundamental = static_cast<std::size_t>(hit - peaks.begin());
      break;
    }
  }
  const double omega_f = peaks[fundamental].omega;
  result.fundamental = omega_f;
  peaks[fundamental].independent = true;
  for (auto& p : peaks) {
    const double n = std::round(p.omega / omega_f);
    if (n >= 1 && near(p.omega, n * omega_f, tol)) p.harmonic = static_cast<int>(n);
  }

  // Further base frequencies: strongest first, each neither a combination of the bases found so
  // far (|m|, |n| ≤ 4) nor commensurate with one of them.
  std::vector<std::size_t> bases{fundamental};
  std::vector<std::size_t> order(peaks.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return peaks[a].c > peaks[b].c; });
  for (std::size_t i : order) {
    if (peaks[i].harmonic != 0 || bases.size() >= 3) continue;
    bool explained = false;
    for (std::size_t a = 0; a < bases.size() && !explained; ++a) {
      if (commensurate(peaks[i].omega, peaks[bases[a]].omega, o.max_denominator, ratio_tol)) explained = true;
      for (std::size_t b = a + 1; b < bases.size() && !explained; ++b) {
        for (int m = -4; m <= 4 && !explained; ++m) {
          for (int n = -4; n <= 4 && !explained; ++n) {
            const double combination = std::abs(m * peaks[bases[a]].omega + n * peaks[bases[b]].omega);
            if ((m != 0 || n != 0) && near(peaks[i].omega, combination, tol * (std::abs(m) + std::abs(n)))) explained = true;
          }
        }
      }
    }
    if (explained) continue;
    for (std::size_t b : bases) result.incommensurate_pairs.emplace_back(std::min(b, i), std::max(b, i));
    peaks[i].independent = true;
    bases.push_back(i);
  }
  return result;
}

}  // namespace rheochaos::analysis

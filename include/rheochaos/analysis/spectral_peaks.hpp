#pragma once
// Peaks of a power spectrum and what they say about the signal: its dominant frequency, the
// fundamental and its harmonics (a periodic signal has nothing else), and independent,
// incommensurate frequencies (a quasi-periodic one has two or more).
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "rheochaos/analysis/power_spectrum.hpp"

namespace rheochaos::analysis {

struct PeakOptions {
  // A peak is a local maximum of C at the second non-zero frequency or above (the first has
  // only the zero-frequency bin below it, so a falling spectrum would peak there) with
  // C ≥ min_prominence × the local background (the median
  // of C over ±max(8 bins, 30 %) around it) and C ≥ min_relative_power × the largest C at ω > 0.
  double min_prominence = 10.0;
  double min_relative_power = 1e-8;
  std::size_t max_peaks = 32;  // the strongest ones are kept
  // Two frequencies agree (ω ≈ nω₀, or ω ≈ mω₁ + nω₂) within tolerance × the spectrum's
  // resolution 2π/T.
  double tolerance = 1.0;
  // A frequency ratio close to p/q with q ≤ max_denominator counts as commensurate: qω and
  // pω_base agree within (p + q)/2 × ratio_tolerance × the resolution. Not the looser
  // `tolerance`: the refined frequencies of a windowed line are good to a few hundredths of a
  // resolution, and with a whole resolution, ratios near enough a p/q of q ≤ 6 are "commensurate"
  // on a short series (1.7 and 1.7√5: √5 is 0.0139 from 9/4, merged below T ≈ 430 with 1,
  // T ≈ 110 with 0.25).
  int max_denominator = 6;
  double ratio_tolerance = 0.25;
  // The fundamental may lie this many times below the dominant peak (period doubling etc.).
  int max_subharmonic = 4;
};

struct Peak {
  double omega = 0.0;       // refined: vertex of the parabola through log C at the 3 top bins
  double c = 0.0;           // C at the top bin
  double prominence = 0.0;  // c / local background
  int harmonic = 0;         // n ≥ 1 if ω ≈ n × fundamental, else 0
  bool independent = false; // a base frequency: the fundamental, or incommensurate with it
};

struct PeakAnalysis {
  std::vector<Peak> peaks;                // in increasing ω
  std::optional<double> omega_peak;       // ω of the largest peak (none: no peak at all)
  std::optional<double> fundamental;      // lowest base frequency of the harmonic series
  std::vector<std::pair<std::size_t, std::size_t>> incommensurate_pairs;  // indices into peaks
  // Every peak is a harmonic of the fundamental (and there is one).
  [[nodiscard]] bool harmonic_series() const;
};

[[nodiscard]] PeakAnalysis find_peaks(const Spectrum& spectrum, const PeakOptions& options = {});

}  // namespace rheochaos::analysis

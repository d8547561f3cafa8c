#pragma once
// Classify a model run: one integration of the state and its tangent vector gives λ₁ ± error
// (lyapunov.hpp) and, sampled on the same trajectory over the averaging window, the series of
// the mean strain rate ⟨γ̇⟩(t) = (1/L)∫γ̇ dy and of max_y |γ̇| — the input of classify() — and
// of the spectrum of ⟨γ̇⟩ (its dominant frequency; lines that disagree with the class are noted:
// a periodic orbit's are harmonics of one frequency, a torus has an incommensurate pair).
#include <atomic>
#include <optional>
#include <vector>

#include "rheochaos/analysis/classification.hpp"
#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/pde/run.hpp"

namespace rheochaos::analysis {

struct RunClassificationSettings {
  // One exponent; the tolerance may end the run only after min_time, so that the series is
  // long enough for the 0–1 test and the Poincaré section.
  LyapunovSettings lyapunov = default_lyapunov();
  // Of the series; 0: 2π/(20 ω_onset) from the linear onset frequency at σ₀
  // (recommended_output_interval), or stable_sample_interval where flow is linearly stable.
  double sample_interval = 0.0;
  static constexpr double stable_sample_interval = 0.05;
  // The automatic interval is at most min_time (else max_time) / this.
  static constexpr double min_samples_per_average = 100;
  ClassificationSettings classification;

  [[nodiscard]] static LyapunovSettings default_lyapunov();
};

struct RunClassification {
  Classification classification;
  LyapunovResult lyapunov;
  double mean_gdot = 0.0, std_gdot = 0.0;  // of ⟨γ̇⟩ over the averaging window (population std)
  double sample_interval = 0.0;
  std::optional<double> omega_peak;        // dominant angular frequency of ⟨γ̇⟩(t), if a spectrum was taken
  std::vector<double> mean_gdot_series;    // ⟨γ̇⟩ every sample_interval over the averaging window
};

// Errors as lyapunov_spectrum; std::invalid_argument also for a negative sample interval.
[[nodiscard]] RunClassification classify_run(const pde::Run& run, const RunClassificationSettings& settings,
                                             const LyapunovObserver& observer = {},
                                             const std::atomic<bool>* stop = nullptr);

}  // namespace rheochaos::analysis

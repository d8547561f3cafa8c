#include "rheochaos/analysis/run_classification.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rheochaos/analysis/sampling.hpp"
#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/base/statistics.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {

LyapunovSettings RunClassificationSettings::default_lyapunov() {
  LyapunovSettings s;
  s.exponents = 1;
  s.transient = 200;
  s.min_time = 500;
  s.max_time = 2000;
  return s;
}

namespace {

// The spectrum of ⟨γ̇⟩: its dominant frequency, and whether its lines agree with the class.
void spectrum_check(RunClassification& out) {
  auto& c = out.classification;
  if (c.kind == DynamicsClass::stationary || c.kind == DynamicsClass::jammed) return;
  const auto report = analyse_spectrum(out.mean_gdot_series, out.sample_interval);
  out.omega_peak = report.peaks.omega_peak;
  if (report.sampling.warning) c.notes.push_back("spectrum: " + *report.sampling.warning);
  if (c.kind == DynamicsClass::periodic && !report.peaks.harmonic_series()) {
    c.notes.push_back("spectrum: the peaks are not all harmonics of one frequency");
  }
  if (c.kind == DynamicsClass::quasi_periodic && report.peaks.incommensurate_pairs.empty()) {
    c.notes.push_back("spectrum: no incommensurate pair of peaks");
  }
}

}  // namespace

RunClassification classify_run(const pde::Run& run, const RunClassificationSettings& settings,
                               const LyapunovObserver& observer, const std::atomic<bool>* stop) {
  base::require_non_negative("sample interval", settings.sample_interval);
  settings.classification.validate();
  const pde::SemiDiscreteSystem system = pde::make_system(run);
  const std::vector<double> u0 = pde::initial_state(run, system);
  LyapunovSettings s = model_settings(run, system, settings.lyapunov);
  s.sample_interval = settings.sample_interval > 0 ? settings.sample_interval
                                                   : recommended_output_interval(system.flow_curve(), system.Gamma(), run.problem.drive.value)
                                                         .value_or(RunClassificationSettings::stable_sample_interval);
  if (settings.sample_interval <= 0) {
    // Near the window's edge the onset frequency → 0 and period/20 can exceed what the averaging
    // time holds (φ = 0.8144, σ₀ = 0.00305: period 1935, 5 samples over t = 500, and the
    // classification refused the series): at least min_samples_per_average samples then.
    const double averaging = s.min_time > 0 ? s.min_time : s.max_time;
    s.sample_interval = std::min(s.sample_interval, averaging / RunClassificationSettings::min_samples_per_average);
  }

  RunClassification out;
  out.sample_interval = s.sample_interval;
  std::vector<double> max_abs;
  const pde::SemiDiscreteSystem sampled_system = system;  // its own work buffers
  const double length = system.discretisation().length();
  const auto sampler = [&](double t, std::span<const double> u) {
    const std::vector<double> state(u.begin(), u.end());
    out.mean_gdot_series.push_back(sampled_system.integrated_strain_rate(t, state) / length);
    const auto fields = sampled_system.fields(t, state);
    double largest = 0.0;
    for (double g : fields.gdot) largest = std::max(largest, std::abs(g));
    max_abs.push_back(largest);
  };
  out.lyapunov = lyapunov_spectrum(model_dynamics(system), run.output.t_start, u0, s, observer, stop, sampler);

  if (out.lyapunov.stopped && out.mean_gdot_series.size() < 8) {
    throw std::runtime_error("stopped at t = " + base::format_value(out.lyapunov.t_end) + " with " +
                             std::to_string(out.mean_gdot_series.size()) + " samples: too few to classify");
  }
  base::RunningStatistics stats;
  for (double g : out.mean_gdot_series) stats.add(g);
  out.mean_gdot = stats.mean();
  out.std_gdot = stats.standard_deviation();
  const auto& series = out.mean_gdot_series;
  const auto tail = std::max<std::size_t>(
      2, static_cast<std::size_t>(settings.classification.tail_fraction * static_cast<double>(series.size())));
  const double tail_max = max_abs.size() >= tail ? *std::max_element(max_abs.end() - static_cast<long>(tail), max_abs.end())
                                                 : std::nan("");
  const LyapunovEstimate lambda{out.lyapunov.lambda.front(), out.lyapunov.lambda_err.front()};
  out.classification = classify(out.sample_interval, series, settings.classification, lambda,
                                std::isfinite(tail_max) ? std::optional<double>(tail_max) : std::nullopt);
  spectrum_check(out);
  return out;
}

}  // namespace rheochaos::analysis

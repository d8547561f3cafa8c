#include "rheochaos/reports/run_text.hpp"

#include <cstdarg>
#include <cstdio>
#include <numbers>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::reports {
namespace {

using base::format_value;

// printf into a std::string (the terminal forms are fixed-width tables).
[[gnu::format(printf, 2, 3)]] void append(std::string& out, const char* format, ...) {
  char line[512];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  if (n > 0) out.append(line, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof line - 1));
}

const char* text(const std::string& s) { return s.c_str(); }

}  // namespace

std::string to_text(const recording::RecordedRun& run, const std::string& output_dir) {
  const auto& outcome = run.outcome;
  const auto& stats = outcome.statistics;
  std::string out;
  append(out, "t = %s%s, <gdot> over the second half = %s +- %s (%ld samples), %lld steps, %lld rhs evaluations\n",
         text(format_value(outcome.t_reached)), outcome.status == pde::RunStatus::stopped ? " (stopped)" : "",
         text(format_value(stats.mean_gdot)), text(format_value(stats.std_gdot)), stats.samples,
         static_cast<long long>(run.record.totals.steps), static_cast<long long>(run.record.totals.rhs_evals));
  if (!output_dir.empty()) append(out, "results written to %s\n", output_dir.c_str());
  return out;
}

std::string to_text(const analysis::LyapunovResult& r) {
  std::string out;
  for (std::size_t i = 0; i < r.lambda.size(); ++i) {
    append(out, "lambda_%zu = %s +- %s\n", i + 1, text(format_value(r.lambda[i])), text(format_value(r.lambda_err[i])));
  }
  const std::string kaplan_yorke = r.kaplan_yorke ? format_value(*r.kaplan_yorke) : r.kaplan_yorke_why.value_or("--");
  append(out, "averaged over t = %s after a transient of %s (QR every %s)%s; <tr J> = %s; Kaplan-Yorke %s\n",
         text(format_value(r.t_average)), text(format_value(r.t_transient)), text(format_value(r.qr_interval)),
         r.converged ? ", tolerance met" : ", tolerance NOT met", text(format_value(r.trace_average)), kaplan_yorke.c_str());
  return out;
}

std::string to_text(const analysis::RunClassification& r) {
  const auto& c = r.classification;
  std::string out(analysis::to_string(c.kind));
  if (c.period) append(out, " with period %s (%d maxima)", text(format_value(*c.period)), c.multiplicity);
  const std::string lambda = r.lyapunov.lambda.empty() ? "--" : format_value(r.lyapunov.lambda[0]);
  const std::string lambda_err = r.lyapunov.lambda_err.empty() ? "--" : format_value(r.lyapunov.lambda_err[0]);
  append(out, "; lambda_1 = %s +- %s, 0-1 K = %s, <gdot> = %s +- %s over t = %s\n", lambda.c_str(), lambda_err.c_str(),
         c.zero_one_K ? text(format_value(*c.zero_one_K)) : "--", text(format_value(r.mean_gdot)),
         text(format_value(r.std_gdot)), text(format_value(r.lyapunov.t_average)));
  for (const auto& note : c.notes) append(out, "note: %s\n", note.c_str());
  return out;
}

std::string to_text(const analysis::SpectrumReport& report, const analysis::UniformSeries& series,
                    const analysis::SpectrumSettings& settings, const SeriesSource& source) {
  const auto& s = report.spectrum;
  const auto& peaks = report.peaks;
  const double two_pi = 2 * std::numbers::pi;
  std::string out;
  append(out, "# %s, %s: %zu samples, dt = %.6g, t = %.6g ... %.6g%s\n", source.file.c_str(), source.column.c_str(),
         series.values.size(), series.dt, series.t0, series.t0 + series.dt * static_cast<double>(series.values.size() - 1),
         series.resampled ? " (resampled)" : "");
  append(out, "# %s spectrum: %zu segment(s), resolution %.6g; mean %.10g, std %.6g%s\n",
         std::string(analysis::to_string(settings.method)).c_str(), s.segments, s.resolution, report.mean,
         report.standard_deviation, report.stationary ? " (stationary)" : "");
  if (peaks.omega_peak) {
    append(out, "# omega_peak = %.8g (period %.8g), fundamental %.8g%s\n", *peaks.omega_peak, two_pi / *peaks.omega_peak,
           *peaks.fundamental, peaks.harmonic_series() ? ", all peaks harmonics of it" : "");
  } else {
    append(out, "# no peaks\n");
  }
  for (const auto& [a, b] : peaks.incommensurate_pairs) {
    append(out, "# incommensurate: %.8g / %.8g = %.8g\n", peaks.peaks[b].omega, peaks.peaks[a].omega,
           peaks.peaks[b].omega / peaks.peaks[a].omega);
  }
  if (const auto& bg = report.background) {
    append(out, "# background C ~ %.4g omega^-%.4g (+- %.2g) on [%.4g, %.4g]\n", bg->amplitude, bg->exponent,
           bg->exponent_error, bg->omega_min, bg->omega_max);
  }
  append(out, "%14s %14s %14s %12s %8s\n", "omega", "period", "C", "prominence", "harmonic");
  for (const auto& p : peaks.peaks) {
    append(out, "%14.8g %14.8g %14.6e %12.4g %8d%s\n", p.omega, two_pi / p.omega, p.c, p.prominence, p.harmonic,
           p.independent ? " independent" : "");
  }
  return out;
}

std::string to_text(const fit::GammaFit& r) {
  std::string out;
  if (r.gamma.at_bound) {  // the covariance error means nothing at the bound: an upper limit only
    append(out, "Gamma <= %.6g (at its lower bound %.6g), chi2/dof = %.4g, %zu points, %zu integrations\n",
           r.profile_hi, r.gamma.value, r.chi2_dof, r.points, r.integrations);
    return out;
  }
  append(out, "Gamma = %.6g +- %.2g (profile interval [%.6g, %.6g]), chi2/dof = %.4g, %zu points, %zu integrations\n",
         r.gamma.value, r.gamma.error, r.profile_lo, r.profile_hi, r.chi2_dof, r.points, r.integrations);
  return out;
}

std::string to_text(const fit::GammaStatisticsFit& r) {
  std::string out;
  append(out, "Gamma = %.6g +- %.2g (profile interval [%.6g, %.6g])%s, chi2/dof = %.4g (dof %zu), %zu integrations\n",
         r.gamma.value, r.gamma.error, r.profile_lo, r.profile_hi, r.gamma.at_bound ? " at the end of the scan" : "",
         r.chi2_dof, r.dof, r.integrations);
  for (const auto& s : r.statistics) {
    append(out, "  %-10s data %.6g +- %.2g   model %.6g +- %.2g   pull %+.2f\n", s.name.c_str(), s.data, s.data_err,
           s.model, s.model_err, s.pull);
  }
  return out;
}

}  // namespace rheochaos::reports

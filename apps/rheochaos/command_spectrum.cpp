// rheochaos spectrum FILE: power spectrum, peaks and ω⁻² background of one column of a time
// series (a model or DEM run's time_series.csv, or any numeric table whose first column is t).
#include <cstdio>
#include <iostream>
#include <numbers>

#include "commands.hpp"
#include "rheochaos/analysis/log_binning.hpp"
#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/csv_writer.hpp"
#include "rheochaos/io/numeric_table.hpp"
#include "rheochaos/reports/spectrum_reports.hpp"

namespace rheochaos::cli {
namespace {

struct SpectrumOptions {
  CommonOptions common;
  std::string file, column, method = "periodogram", window = "hann", detrend = "constant", average = "mean";
  std::size_t segment_length = 0;
  double resolution = 0.0, overlap = 0.5, t_min = -HUGE_VAL, prominence = 10.0;
  bool resample = false;
  int bins_per_decade = 10;
};

// The column named `wanted`, or at that position counted from 1; default mean_gdot, else the
// second column. Time is the column "t", else the first.
std::size_t pick_column(const io::NumericTable& table, const std::string& wanted) {
  const auto& names = table.names;
  const auto named = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t j = 0; j < names.size(); ++j) if (names[j] == name) return j;
    return std::nullopt;
  };
  if (wanted.empty()) return named("mean_gdot").value_or(1);
  if (const auto j = named(wanted)) return *j;
  if (wanted.size() <= 6 && wanted.find_first_not_of("0123456789") == std::string::npos) {
    const auto position = std::stoul(wanted);
    if (position >= 1 && position <= table.columns.size()) return position - 1;
  }
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("--column '" + wanted + "' is not a column of the table (" +
                              (list.empty() ? std::to_string(table.columns.size()) + " unnamed columns" : list) + ")");
}

int run(const SpectrumOptions& o) {
  if (o.bins_per_decade < 1) {
    throw std::invalid_argument("--bins-per-decade " + std::to_string(o.bins_per_decade) + " must be >= 1");
  }
  io::NumericTable table;
  try {
    table = io::read_numeric_table(o.file);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // an unreadable or malformed input is bad input
  }
  if (table.columns.size() < 2) throw std::invalid_argument("'" + o.file + "' has one column; need t and a value");
  const std::size_t value_column = pick_column(table, o.column);
  const auto& names = table.names;
  const std::string column_name = names.empty() ? "column " + std::to_string(value_column + 1) : names[value_column];
  std::size_t time_column = 0;
  for (std::size_t j = 0; j < names.size(); ++j) if (names[j] == "t") time_column = j;
  std::vector<double> t, x;
  for (std::size_t i = 0; i < table.columns[0].size(); ++i) {
    if (table.columns[time_column][i] < o.t_min) continue;
    t.push_back(table.columns[time_column][i]);
    x.push_back(table.columns[value_column][i]);
  }
  analysis::UniformSeriesOptions uniform;
  uniform.non_uniform = o.resample ? analysis::NonUniformSampling::resample : analysis::NonUniformSampling::refuse;
  const auto series = analysis::make_uniform_series(t, x, uniform);

  analysis::SpectrumSettings settings;
  settings.method = analysis::parse_spectrum_method(o.method);
  settings.welch = {o.segment_length, o.resolution, o.overlap, analysis::parse_window(o.window),
                    analysis::parse_detrend(o.detrend), analysis::parse_averaging(o.average)};
  settings.peaks.min_prominence = o.prominence;
  const auto report = analysis::analyse_spectrum(series.values, series.dt, settings);
  const auto& s = report.spectrum;
  const auto& peaks = report.peaks;
  if (report.sampling.warning) std::cerr << "rheochaos: warning: " << *report.sampling.warning << '\n';

  if (!o.common.output_dir.empty()) {
    const auto dir = prepare_output_dir(o.common.output_dir);
    auto meta = io::provenance();
    for (const auto& [key, value] : io::Metadata{{"command", "spectrum"}, {"input", o.file}, {"column", column_name},
                                                 {"method", o.method}, {"sample_interval", base::format_value(series.dt)},
                                                 {"resolution", base::format_value(s.resolution)},
                                                 {"mean", base::format_value(report.mean)},
                                                 {"std", base::format_value(report.standard_deviation)},
                                                 {"stationary", report.stationary ? "true" : "false"},
                                                 {"omega_peak", peaks.omega_peak ? base::format_value(*peaks.omega_peak) : "none"},
                                                 {"fundamental", peaks.fundamental ? base::format_value(*peaks.fundamental) : "none"},
                                                 {"convention", "c = two-sided FT of the autocorrelation; sum(density*domega) = variance"}}) {
      meta.emplace_back(key, value);
    }
    io::CsvWriter full(dir / "spectrum.csv", {"omega", "c", "density"}, meta);
    for (std::size_t j = 0; j < s.omega.size(); ++j) full.write_row({s.omega[j], s.c[j], s.density[j]});
    const auto binned = analysis::log_binned(s, o.bins_per_decade);
    io::CsvWriter log(dir / "spectrum_log.csv", {"omega", "c", "density", "count"}, meta);
    for (std::size_t j = 0; j < binned.omega.size(); ++j) {
      log.write_row({binned.omega[j], binned.c[j], binned.density[j], static_cast<double>(binned.counts[j])});
    }
  }

  if (o.common.json) {
    print_json(reports::to_json(report, series, settings, {o.file, column_name}));
    return 0;
  }
  std::printf("# %s, %s: %zu samples, dt = %.6g, t = %.6g ... %.6g%s\n", o.file.c_str(), column_name.c_str(),
              series.values.size(), series.dt, series.t0, series.t0 + series.dt * static_cast<double>(series.values.size() - 1),
              series.resampled ? " (resampled)" : "");
  std::printf("# %s spectrum: %zu segment(s), resolution %.6g; mean %.10g, std %.6g%s\n", o.method.c_str(), s.segments,
              s.resolution, report.mean, report.standard_deviation, report.stationary ? " (stationary)" : "");
  if (peaks.omega_peak) {
    std::printf("# omega_peak = %.8g (period %.8g), fundamental %.8g%s\n", *peaks.omega_peak, 2 * std::numbers::pi / *peaks.omega_peak,
                *peaks.fundamental, peaks.harmonic_series() ? ", all peaks harmonics of it" : "");
  } else {
    std::printf("# no peaks\n");
  }
  for (const auto& [a, b] : peaks.incommensurate_pairs) {
    std::printf("# incommensurate: %.8g / %.8g = %.8g\n", peaks.peaks[b].omega, peaks.peaks[a].omega, peaks.peaks[b].omega / peaks.peaks[a].omega);
  }
  if (report.background) {
    std::printf("# background C ~ %.4g omega^-%.4g (+- %.2g) on [%.4g, %.4g]\n", report.background->amplitude,
                report.background->exponent, report.background->exponent_error, report.background->omega_min, report.background->omega_max);
  }
  std::printf("%14s %14s %14s %12s %8s\n", "omega", "period", "C", "prominence", "harmonic");
  for (const auto& p : peaks.peaks) {
    std::printf("%14.8g %14.8g %14.6e %12.4g %8d%s\n", p.omega, 2 * std::numbers::pi / p.omega, p.c, p.prominence, p.harmonic,
                p.independent ? " independent" : "");
  }
  return 0;
}

}  // namespace

void register_spectrum(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<SpectrumOptions>();
  auto* sub = app.add_subcommand("spectrum", "Power spectrum C(omega), peaks and background of a time series");
  add_common_options(*sub, o->common);
  sub->add_option("file", o->file, "Time series CSV (t first or named 't')")->required();
  sub->add_option("--column", o->column, "Column name or position from 1 (default mean_gdot, else the 2nd)");
  sub->add_option("--t-min", o->t_min, "Leave out rows before this time (transient)")->check(Finite);
  sub->add_option("--method", o->method, "periodogram (Hann-windowed; lines) | welch (averaged; noise) | autocorrelation (the paper's definition)")
      ->check(CLI::IsMember({"periodogram", "welch", "autocorrelation"}))->capture_default_str();
  sub->add_option("--segment-length", o->segment_length, "Welch: samples per segment (default N/4)");
  sub->add_option("--resolution", o->resolution, "Wanted resolution in omega: refuses shorter series; sets Welch's segments")->check(Finite);
  sub->add_option("--overlap", o->overlap, "Welch: overlap fraction of segments")->check(Finite)->capture_default_str();
  sub->add_option("--window", o->window, "boxcar | hann | hamming | blackman")->capture_default_str();
  sub->add_option("--detrend", o->detrend, "none | constant | linear")->capture_default_str();
  sub->add_option("--average", o->average, "Welch: mean | median")->capture_default_str();
  sub->add_option("--prominence", o->prominence, "Peak: minimum C / local background")->check(Finite)->capture_default_str();
  sub->add_option("--bins-per-decade", o->bins_per_decade, "Log-binned output (--output)")->capture_default_str();
  sub->add_flag("--resample", o->resample, "Interpolate non-uniformly sampled data (else refused)");
  registry.push_back({sub, [o] { return run(*o); }});
}

}  // namespace rheochaos::cli

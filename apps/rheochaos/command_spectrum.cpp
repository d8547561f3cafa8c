// rheochaos spectrum FILE: power spectrum, peaks and ω⁻² background of one column of a time
// series (a model or DEM run's time_series.csv, or any numeric table whose first column is t).
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/io/series_file.hpp"
#include "rheochaos/recording/spectrum_files.hpp"
#include "rheochaos/reports/run_text.hpp"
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

int run(const SpectrumOptions& o) {
  if (o.bins_per_decade < 1) {
    throw std::invalid_argument("--bins-per-decade " + std::to_string(o.bins_per_decade) + " must be >= 1");
  }
  const auto column = io::read_series_column(o.file, o.column, o.t_min);
  analysis::UniformSeriesOptions uniform;
  uniform.non_uniform = o.resample ? analysis::NonUniformSampling::resample : analysis::NonUniformSampling::refuse;
  const auto series = analysis::make_uniform_series(column.t, column.values, uniform);

  analysis::SpectrumSettings settings;
  settings.method = analysis::parse_spectrum_method(o.method);
  settings.welch = {o.segment_length, o.resolution, o.overlap, analysis::parse_window(o.window),
                    analysis::parse_detrend(o.detrend), analysis::parse_averaging(o.average)};
  settings.peaks.min_prominence = o.prominence;
  const auto report = analysis::analyse_spectrum(series.values, series.dt, settings);
  if (report.sampling.warning) std::cerr << "rheochaos: warning: " << *report.sampling.warning << '\n';
  const analysis::SeriesSource source{o.file, column.name};
  if (!o.common.output_dir.empty()) {
    recording::write_spectrum_files(o.common.output_dir, report, series, settings, source, o.bins_per_decade);
  }
  return print_result(o.common, reports::to_json(report, series, settings, source),
                      reports::to_text(report, series, settings, source));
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

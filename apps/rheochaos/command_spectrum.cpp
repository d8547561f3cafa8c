// rheochaos spectrum FILE: power spectrum, peaks and ω⁻² background of one column of a time
// series (a model or DEM run's time_series.csv, or any numeric table whose first column is t).
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/io/series_file.hpp"
#include "rheochaos/options/analysis_options.hpp"
#include "rheochaos/recording/spectrum_files.hpp"
#include "rheochaos/reports/run_text.hpp"
#include "rheochaos/reports/spectrum_reports.hpp"

namespace rheochaos::cli {
namespace {

using SpectrumOptions = TableOptions<options::SpectrumRequest>;

int run(const SpectrumOptions& o) {
  const auto& r = o.request;
  const auto settings = r.settings();
  const auto column = io::read_series_column(r.file, r.column, r.t_min.value_or(-HUGE_VAL));
  analysis::UniformSeriesOptions uniform;
  uniform.non_uniform = r.resample ? analysis::NonUniformSampling::resample : analysis::NonUniformSampling::refuse;
  const auto series = [&] {
    try {
      return analysis::make_uniform_series(column.t, column.values, uniform);
    } catch (const std::invalid_argument& e) {
      if (r.resample) throw;
      throw std::invalid_argument(std::string(e.what()) + " (--resample interpolates it)");
    }
  }();
  const auto report = analysis::analyse_spectrum(series.values, series.dt, settings);
  if (report.sampling.warning) std::cerr << "rheochaos: warning: " << *report.sampling.warning << '\n';
  const analysis::SeriesSource source{r.file, column.name};
  if (!o.common.output_dir.empty()) {
    recording::write_spectrum_files(o.common.output_dir, report, series, settings, source, r.bins_per_decade);
  }
  return print_result(o.common, reports::to_json(report, series, settings, source),
                      reports::to_text(report, series, settings, source));
}

}  // namespace

void register_spectrum(CLI::App& app, Registry& registry) {
  add_table_command(app, registry, "spectrum", "Power spectrum C(omega), peaks and background of a time series",
                    options::add_spectrum_options, run);
}

}  // namespace rheochaos::cli

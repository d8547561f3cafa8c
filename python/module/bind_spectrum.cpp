// rheochaos.spectrum: the `spectrum` command on arrays — the report's fields (as --json) plus
// the spectrum itself as NumPy arrays; rheochaos.series_statistics: analysis::series_statistics
// (the statistics `fit gamma --from statistics` compares) on arrays.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "numpy_arrays.hpp"
#include "rheochaos/analysis/series_statistics.hpp"
#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/reports/series_statistics_report.hpp"
#include "rheochaos/reports/spectrum_reports.hpp"

namespace py = pybind11;

namespace rheochaos::python {
using Array = InputArray;

namespace {

// The sample times: t as given, or i·dt.
std::vector<double> sample_times(std::size_t samples, const std::optional<Array>& t, std::optional<double> dt) {
  std::vector<double> times;
  if (t) {
    if (dt) throw std::invalid_argument("give t or dt, not both");
    const auto given = as_span(*t, "t");
    times.assign(given.begin(), given.end());
  } else {
    if (!dt) throw std::invalid_argument("give the sample times t or the sample interval dt");
    if (!(std::isfinite(*dt) && *dt > 0)) throw std::invalid_argument("dt = " + std::to_string(*dt) + " must be > 0");
    times.resize(samples);
    for (std::size_t i = 0; i < times.size(); ++i) times[i] = static_cast<double>(i) * *dt;
  }
  return times;
}

}  // namespace

void bind_spectrum(py::module_& m) {
  m.def(
      "_series_statistics",
      [](const Array& x, std::optional<Array> t, std::optional<double> dt, std::size_t blocks,
         std::size_t frequency_blocks, double omega_min, double omega_max) {
        const auto values = as_span(x, "x");
        const std::vector<double> times = sample_times(values.size(), t, dt);
        analysis::SeriesStatisticsSettings settings;
        settings.blocks = blocks;
        settings.frequency_blocks = frequency_blocks;
        settings.omega_min = omega_min;
        settings.omega_max = omega_max;
        std::optional<analysis::SeriesStatistics> statistics;
        double interval = 0.0;
        {
          py::gil_scoped_release release;
          const auto series = analysis::make_uniform_series(times, values);  // refuses non-uniform t
          interval = series.dt;
          statistics = analysis::series_statistics(series.values, series.dt, settings);
        }
        auto result = to_python(reports::to_json(*statistics)).cast<py::dict>();
        result["dt"] = interval;
        return result;
      },
      py::arg("x"), py::arg("t"), py::arg("dt"), py::arg("blocks"), py::arg("frequency_blocks"), py::arg("omega_min"),
      py::arg("omega_max"));
  m.def(
      "_spectrum",
      [](const Array& x, std::optional<Array> t, std::optional<double> dt, const std::string& method,
         std::size_t segment_length, double resolution, double overlap, const std::string& window,
         const std::string& detrend, const std::string& average, double prominence, bool resample,
         const std::string& column) {
        const auto values = as_span(x, "x");
        const std::vector<double> times = sample_times(values.size(), t, dt);
        analysis::UniformSeriesOptions uniform;
        uniform.non_uniform = resample ? analysis::NonUniformSampling::resample : analysis::NonUniformSampling::refuse;
        analysis::SpectrumSettings settings;
        settings.method = analysis::parse_spectrum_method(method);
        settings.welch = {segment_length, resolution, overlap, analysis::parse_window(window),
                          analysis::parse_detrend(detrend), analysis::parse_averaging(average)};
        settings.peaks.min_prominence = prominence;
        std::optional<analysis::UniformSeries> series;
        std::optional<analysis::SpectrumReport> report;
        {
          py::gil_scoped_release release;
          series = analysis::make_uniform_series(times, values, uniform);
          report = analysis::analyse_spectrum(series->values, series->dt, settings);
        }
        auto result = to_python(reports::to_json(*report, *series, settings, {"", column})).cast<py::dict>();
        result["omega"] = to_numpy(std::move(report->spectrum.omega));
        result["c"] = to_numpy(std::move(report->spectrum.c));
        result["density"] = to_numpy(std::move(report->spectrum.density));
        return result;
      },
      py::arg("x"), py::arg("t"), py::arg("dt"), py::arg("method"), py::arg("segment_length"), py::arg("resolution"),
      py::arg("overlap"), py::arg("window"), py::arg("detrend"), py::arg("average"), py::arg("prominence"),
      py::arg("resample"), py::arg("column"));
}

}  // namespace rheochaos::python

// rheochaos.model_units, rheochaos.fit_flowcurve, rheochaos.fit_gamma and rheochaos.fit_gamma_statistics: the
// `fit flowcurve` and `fit gamma [--from statistics]` commands (fit::study_flow_curves,
// fit::fit_gamma_step, fit::fit_gamma_statistics) on files — CSV files or LAMMPS logs — read as
// the CLI reads them (recording/fit_files.hpp), or on arrays; the
// dicts are the commands' --json (reports/fit_reports.hpp).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "numpy_arrays.hpp"
#include "rheochaos/fit/flow_curve_study.hpp"
#include "rheochaos/fit/gamma_fit.hpp"
#include "rheochaos/fit/gamma_statistics_fit.hpp"
#include "rheochaos/fit/model_units.hpp"
#include "rheochaos/recording/fit_files.hpp"
#include "rheochaos/recording/flow_curve_fit_directory.hpp"
#include "rheochaos/reports/fit_reports.hpp"
#include "run_spec.hpp"

namespace py = pybind11;

namespace rheochaos::python {
namespace {

std::vector<double> values(const std::optional<InputArray>& a, const std::string& name) {
  if (!a) return {};
  const auto s = as_span(*a, name);
  return {s.begin(), s.end()};
}

// One data set; a file is read as the CLI reads it (unreadable: ValueError).
struct CurveInput {
  std::optional<std::string> file;
  std::optional<double> phi;
  std::optional<InputArray> sigma, gdot, sigma_err, gdot_err;
  std::optional<std::vector<bool>> jammed;  // one flag per point: a constraint g(sigma) <= 0
};

// A file (a CSV flow curve or a LAMMPS log's point) as the CLI reads it, or arrays.
recording::FlowCurveInput load(const CurveInput& in, const recording::FlowCurveReading& reading, std::size_t& dropped) {
  if (in.file) {
    auto how = reading;
    how.phi = in.phi;
    auto input = recording::read_flow_curve_input(*in.file, how);
    dropped += input.dropped;
    return input;
  }
  const bool ignore_errors = reading.ignore_errors;
  const auto jammed_below = reading.jammed_below;
  if (!in.sigma || !in.gdot) throw std::invalid_argument("a flow curve needs sigma and gdot (or a file)");
  fit::FlowCurveData d;
  d.source = "arrays";
  d.sigma = values(in.sigma, "sigma");
  d.gdot = values(in.gdot, "gdot");
  if (!ignore_errors) {
    d.sigma_err = values(in.sigma_err, "sigma_err");
    d.gdot_err = values(in.gdot_err, "gdot_err");
  }
  if (in.phi) d.phi = *in.phi;
  if (in.jammed) {
    if (in.jammed->size() != d.sigma.size()) throw std::invalid_argument("jammed needs one flag per point");
    d.jammed = *in.jammed;
  }
  if (jammed_below) d.mark_jammed_below(*jammed_below);
  if (reading.drop_unestimated) dropped += d.drop_unestimated_errors();
  return {std::move(d), false, 0};
}

}  // namespace

void bind_fit(py::module_& m) {
  py::class_<CurveInput>(m, "CurveInput")
      .def(py::init<>())
      .def_readwrite("file", &CurveInput::file)
      .def_readwrite("phi", &CurveInput::phi)
      .def_readwrite("sigma", &CurveInput::sigma)
      .def_readwrite("gdot", &CurveInput::gdot)
      .def_readwrite("sigma_err", &CurveInput::sigma_err)
      .def_readwrite("gdot_err", &CurveInput::gdot_err)
      .def_readwrite("jammed", &CurveInput::jammed);

  // fit::model_units: the model's units (b = c = 1, density 1) in the data's, as the fit's
  // --json names them (stress_unit, ..., plate_mass_unit; length and plate mass need a density).
  m.def(
      "model_units",
      [](double b, double c, std::optional<double> density) {
        const fit::ModelUnits u = fit::model_units(b, c, density);
        py::dict d;
        d["stress_unit"] = u.stress;
        d["rate_unit"] = u.rate;
        d["time_unit"] = u.time;
        d["length_unit"] = u.length;
        d["plate_mass_unit"] = u.plate_mass;
        d["density"] = density ? py::cast(*density) : py::none();
        return d;
      },
      py::arg("b"), py::arg("c"), py::arg("density") = py::none());

  m.def(
      "_fit_flowcurve",
      [](const std::vector<CurveInput>& curves, bool ignore_errors, bool drop_unestimated, bool no_law,
         std::optional<double> density, std::optional<double> jammed_below, std::optional<double> constraint_tolerance,
         const std::string& format, double transient, int blocks, std::optional<std::string> output) {
        if (curves.empty()) throw std::invalid_argument("no flow curve given");
        recording::FlowCurveReading reading;
        reading.ignore_errors = ignore_errors;
        reading.drop_unestimated = drop_unestimated;
        reading.jammed_below = jammed_below;
        reading.format = recording::parse_data_format(format);
        reading.lammps = {transient, blocks};
        std::vector<recording::FlowCurveInput> inputs;
        std::size_t dropped = 0;
        for (const auto& c : curves) inputs.push_back(load(c, reading, dropped));
        const auto data = recording::assemble_flow_curves(std::move(inputs));
        fit::FlowCurveStudySettings settings{!no_law, density, {}};
        settings.fit.constraint_tolerance = constraint_tolerance;
        std::optional<fit::FlowCurveStudy> s;
        {
          py::gil_scoped_release release;
          s = fit::study_flow_curves(data, settings);
        }
        const auto report = reports::to_json(s->flow, s->law_or_null(), s->units);
        if (output) recording::write_flow_curve_fit_directory(*output, report.dump(2), data, *s);
        auto result = to_python(report).cast<py::dict>();
        result["valid_model"] = s->flow.valid_model();
        result["dropped_unestimated"] = dropped;
        return result;
      },
      py::arg("curves"), py::arg("ignore_errors"), py::arg("drop_unestimated"), py::arg("no_law"), py::arg("density"),
      py::arg("jammed_below"), py::arg("constraint_tolerance"), py::arg("format"), py::arg("transient"), py::arg("blocks"),
      py::arg("output"));

  m.def(
      "_fit_gamma",
      [](const model::ModelSpec& model, const RunSpec& spec, std::optional<std::string> file,
         std::optional<InputArray> t, std::optional<InputArray> gdot, std::optional<InputArray> gdot_err,
         double sigma_before, double t_step, double gamma_min, double gamma_max, const std::string& format,
         const std::string& error_model) {
        fit::StepExperiment e;
        e.run = to_run(model, spec);
        e.sigma_before = sigma_before;
        fit::StepResponseData data;
        if (file) {
          if (t || gdot) throw std::invalid_argument("give a file or the arrays t, gdot, not both");
          data = recording::read_step_response(*file, t_step, recording::parse_data_format(format));
        } else {
          if (!t || !gdot) throw std::invalid_argument("give a file or the arrays t and gdot");
          const auto times = values(t, "t"), rates = values(gdot, "gdot"), errors = values(gdot_err, "gdot_err");
          if (rates.size() != times.size()) throw std::invalid_argument("t and gdot differ in length");
          if (!errors.empty() && errors.size() != times.size()) throw std::invalid_argument("gdot_err and t differ in length");
          data.source = "arrays";
          for (std::size_t i = 0; i < times.size(); ++i) {  // as read_step_response: after the step, timed from it
            if (times[i] > t_step) {
              data.t.push_back(times[i] - t_step);
              data.gdot.push_back(rates[i]);
              if (!errors.empty()) data.gdot_err.push_back(errors[i]);
            }
          }
        }
        fit::GammaFitSettings settings;
        settings.gamma_min = gamma_min;
        settings.gamma_max = gamma_max;
        settings.errors = fit::residual_correlation_from_name(error_model);
        std::optional<fit::GammaFit> r;
        {
          py::gil_scoped_release release;
          r = fit::fit_gamma_step(data, e, settings);
        }
        return to_python(reports::to_json(*r, data));
      },
      py::arg("model"), py::arg("run"), py::arg("file"), py::arg("t"), py::arg("gdot"), py::arg("gdot_err"),
      py::arg("sigma_before"), py::arg("t_step"), py::arg("gamma_min"), py::arg("gamma_max"), py::arg("format"),
      py::arg("errors"));

  m.def(
      "_fit_gamma_statistics",
      [](const model::ModelSpec& model, const RunSpec& spec, std::optional<std::string> file,
         std::optional<InputArray> t, std::optional<InputArray> gdot, double t_start, double transient,
         double gamma_min, double gamma_max, int scan_points, const std::string& frequency, std::size_t blocks, bool correlated,
         double omega_min, double omega_max, const std::string& format) {
        fit::StressRunExperiment e;
        e.run = to_run(model, spec);
        e.transient = transient;
        fit::RateSeriesData data;
        if (file) {
          if (t || gdot) throw std::invalid_argument("give a file or the arrays t, gdot, not both");
          data = recording::read_rate_series(*file, t_start, recording::parse_data_format(format));
        } else {
          if (!t || !gdot) throw std::invalid_argument("give a file or the arrays t and gdot");
          const auto times = values(t, "t"), rates = values(gdot, "gdot");
          if (rates.size() != times.size()) throw std::invalid_argument("t and gdot differ in length");
          data.source = "arrays";
          for (std::size_t i = 0; i < times.size(); ++i) {  // as read_rate_series: the rows after t_start
            if (times[i] > t_start) data.t.push_back(times[i]), data.gdot.push_back(rates[i]);
          }
        }
        fit::GammaStatisticsSettings settings;
        settings.gamma_min = gamma_min;
        settings.gamma_max = gamma_max;
        settings.scan_points = scan_points;
        settings.frequency = fit::frequency_statistic_from_name(frequency);
        settings.statistics.blocks = blocks;
        settings.correlated = correlated;
        settings.statistics.omega_min = omega_min;
        settings.statistics.omega_max = omega_max;
        std::optional<fit::GammaStatisticsFit> r;
        {
          py::gil_scoped_release release;
          r = fit::fit_gamma_statistics(data, e, settings);
        }
        return to_python(reports::to_json(*r, data));
      },
      py::arg("model"), py::arg("run"), py::arg("file"), py::arg("t"), py::arg("gdot"), py::arg("t_start"),
      py::arg("transient"), py::arg("gamma_min"), py::arg("gamma_max"), py::arg("scan_points"), py::arg("frequency"), py::arg("blocks"), py::arg("correlated"),
      py::arg("omega_min"), py::arg("omega_max"), py::arg("format"));
}

}  // namespace rheochaos::python

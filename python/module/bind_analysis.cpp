// rheochaos.lyapunov and rheochaos.classify: the `lyapunov` and `classify` commands —
// analysis::lyapunov_spectrum and analysis::classify_run on the run a RunSpec describes (or a
// validation system), with the GIL released and the Python observer called after every QR
// interval; the dicts are the commands' --json (reports/lyapunov_report.hpp,
// classification_report.hpp, and reports::run_parameters).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "lyapunov_args.hpp"
#include "numpy_arrays.hpp"
#include "python_callbacks.hpp"
#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/run_classification.hpp"
#include "rheochaos/analysis/test_systems.hpp"
#include "rheochaos/reports/classification_report.hpp"
#include "rheochaos/reports/lyapunov_report.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "run_spec.hpp"

namespace py = pybind11;

namespace rheochaos::python {
namespace {

analysis::LyapunovObserver progress_observer(PythonCallbacks& callbacks) {
  return [&callbacks](const analysis::LyapunovProgress& p) {
    callbacks.call([&p] {
      py::dict d;
      d["t"] = p.t;
      d["transient"] = p.transient;
      d["t_average"] = p.t_average;
      d["qr_interval"] = p.qr_interval;
      d["lambda"] = p.lambda;
      d["lambda_err"] = p.lambda_err;
      return d;
    });
  };
}

nlohmann::json with_run_parameters(nlohmann::json report, const pde::Run& run) {
  report.update(reports::run_parameters(run));  // as the commands: the run's phi, sigma, gamma, length, points
  return report;
}

py::dict finish(const nlohmann::json& report, const PythonCallbacks& callbacks) {
  auto result = to_python(report).cast<py::dict>();
  result["interrupt"] = callbacks.exception();
  return result;
}

}  // namespace

void bind_analysis(py::module_& m) {
  bind_lyapunov_args(m);

  m.def(
      "_lyapunov",
      [](const model::ModelSpec& model, const RunSpec& spec, const LyapunovArgs& args, const std::string& system,
         int size, double forcing, py::object observer) {
        analysis::LyapunovSettings settings;
        args.apply(settings);
        if (system != "model" && system != "lorenz" && system != "lorenz96") {
          throw std::invalid_argument("system '" + system + "' is not model | lorenz | lorenz96");
        }
        PythonCallbacks callbacks(std::move(observer));
        nlohmann::json report;
        if (system == "model") {
          const auto run = to_run(model, spec);
          analysis::LyapunovResult r;
          {
            py::gil_scoped_release release;
            r = analysis::lyapunov_spectrum(run, settings, progress_observer(callbacks), callbacks.stop_flag());
          }
          report = with_run_parameters(reports::to_json(r), run);
        } else {
          const auto example = system == "lorenz" ? analysis::lorenz() : analysis::lorenz96(size, forcing);
          settings.integrator.rtol = spec.rtol;
          settings.integrator.atol = spec.atol;
          settings.integrator.max_step = spec.max_step;
          analysis::LyapunovResult r;
          {
            py::gil_scoped_release release;
            r = analysis::lyapunov_spectrum(example.system, 0.0, example.initial_state, settings,
                                            progress_observer(callbacks), callbacks.stop_flag());
          }
          report = reports::to_json(r);
        }
        return finish(report, callbacks);
      },
      py::arg("model"), py::arg("run"), py::arg("lyapunov"), py::arg("system"), py::arg("size"), py::arg("forcing"),
      py::arg("observer"));

  m.def(
      "_classify",
      [](const model::ModelSpec& model, const RunSpec& spec, const LyapunovArgs& args, double sample_interval,
         py::object observer) {
        analysis::RunClassificationSettings settings;
        args.apply(settings.lyapunov);
        settings.sample_interval = sample_interval;
        const auto run = to_run(model, spec);
        PythonCallbacks callbacks(std::move(observer));
        std::optional<analysis::RunClassification> r;
        {
          py::gil_scoped_release release;
          r = analysis::classify_run(run, settings, progress_observer(callbacks), callbacks.stop_flag());
        }
        auto result = finish(with_run_parameters(reports::to_json(*r), run), callbacks);
        result["mean_gdot_series"] = to_numpy(std::move(r->mean_gdot_series));
        return result;
      },
      py::arg("model"), py::arg("run"), py::arg("lyapunov"), py::arg("sample_interval"), py::arg("observer"));
}

}  // namespace rheochaos::python

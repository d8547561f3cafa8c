// rheochaos.integrate: the `integrate` command as one call — recording::run_recorded (the CLI's
// files, checkpoints and resume when given a directory) with the GIL released, the summary of
// reports::to_json(Run, RecordedRun) (the command's --json), and the output series, the fields
// if asked for and the final state as NumPy arrays.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fstream>
#include <optional>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "numpy_arrays.hpp"
#include "python_callbacks.hpp"
#include "rheochaos/io/time_series_writer.hpp"
#include "rheochaos/recording/pde_recorded_run.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "run_spec.hpp"

namespace py = pybind11;

namespace rheochaos::python {
namespace {

// The output series (without a directory: the CSV's rows are not written) and every k-th field.
struct Collector final : pde::Observer {
  explicit Collector(int every) : field_every(every) {}
  void on_output(const pde::Snapshot& s) override {
    rows.push_back({s.t, s.mean_gdot, s.wall_velocity, s.min_sigma, s.max_sigma, s.min_gdot, s.max_gdot,
                    static_cast<double>(s.stats.steps), static_cast<double>(s.stats.rhs_evals),
                    static_cast<double>(s.stats.jac_evals)});
    if (field_every > 0 && (outputs++ % field_every == 0)) {
      if (y.empty()) y = s.y;
      field_t.push_back(s.t);
      sigma.insert(sigma.end(), s.sigma.begin(), s.sigma.end());
      w.insert(w.end(), s.w.begin(), s.w.end());
      gdot.insert(gdot.end(), s.gdot.begin(), s.gdot.end());
    }
  }
  int field_every;
  std::size_t outputs = 0;
  std::vector<io::TimeSeriesRow> rows;
  std::vector<double> y, field_t, sigma, w, gdot;
};

// The Python observer: each output as a dict (copies: the snapshot is valid during the call only).
struct PythonObserver final : pde::Observer {
  explicit PythonObserver(PythonCallbacks& c) : callbacks(c) {}
  void on_output(const pde::Snapshot& s) override {
    callbacks.call([&s] {
      py::dict d;
      d["t"] = s.t;
      d["mean_gdot"] = s.mean_gdot;
      d["wall_velocity"] = s.wall_velocity;
      d["sigma_min"] = s.min_sigma;
      d["sigma_max"] = s.max_sigma;
      d["gdot_min"] = s.min_gdot;
      d["gdot_max"] = s.max_gdot;
      d["y"] = copy_to_numpy(s.y);
      d["sigma"] = copy_to_numpy(s.sigma);
      d["w"] = copy_to_numpy(s.w);
      d["gdot"] = copy_to_numpy(s.gdot);
      return d;
    });
  }
  PythonCallbacks& callbacks;
};

py::dict series_dict(const std::vector<io::TimeSeriesRow>& rows) {
  const auto& names = io::time_series_columns();
  std::vector<std::vector<double>> columns(names.size());
  for (const auto& r : rows) {
    columns[0].push_back(r.t);
    columns[1].push_back(r.mean_gdot);
    columns[2].push_back(r.wall_velocity);
    columns[3].push_back(r.sigma_min);
    columns[4].push_back(r.sigma_max);
    columns[5].push_back(r.gdot_min);
    columns[6].push_back(r.gdot_max);
    columns[7].push_back(r.steps);
    columns[8].push_back(r.rhs_evals);
    columns[9].push_back(r.jac_evals);
  }
  py::dict d;
  for (std::size_t k = 0; k < names.size(); ++k) d[py::str(names[k])] = to_numpy(std::move(columns[k]));
  return d;
}

// t, y, sigma, w, gdot (and the raw unknowns, which resume= takes back) of a state.
py::dict state_dict(const pde::Run& run, const pde::State& state) {
  py::dict d;
  d["t"] = state.t;
  if (state.unknowns.empty()) return d;
  const auto system = pde::make_system(run);
  auto fields = system.fields(state.t, state.unknowns);
  d["y"] = copy_to_numpy(system.discretisation().nodes());
  d["sigma"] = to_numpy(std::move(fields.sigma));
  d["w"] = to_numpy(std::move(fields.w));
  d["gdot"] = to_numpy(std::move(fields.gdot));
  d["unknowns"] = copy_to_numpy(state.unknowns);
  return d;
}

py::dict integrate(const model::ModelSpec& model, const RunSpec& spec, const std::string& output, bool resume,
                   bool force, int field_every, double checkpoint_interval, int fields, py::object observer,
                   std::optional<InputArray> resume_unknowns, double resume_t, std::optional<InputArray> earlier_t,
                   std::optional<InputArray> earlier_mean_gdot) {
  pde::Run run = to_run(model, spec);
  if (field_every < 0) throw std::invalid_argument("field_every = " + std::to_string(field_every) + " must be >= 0");
  if (fields < 0) throw std::invalid_argument("fields = " + std::to_string(fields) + " must be >= 0");
  if (resume && force) throw std::invalid_argument("resume and force exclude each other");
  if (resume && output.empty()) throw std::invalid_argument("resume needs output=DIR");
  if (resume_unknowns) {
    if (!output.empty()) throw std::invalid_argument("a state to continue from and output=DIR exclude each other (resume=True continues a directory)");
    const auto u = as_span(*resume_unknowns, "state['unknowns']");
    run.resume = pde::Resume{pde::State{resume_t, {u.begin(), u.end()}}, {}};
    if (earlier_t && earlier_mean_gdot) {
      const auto t = as_span(*earlier_t, "series['t']");
      const auto g = as_span(*earlier_mean_gdot, "series['mean_gdot']");
      if (t.size() != g.size()) throw std::invalid_argument("series['t'] and series['mean_gdot'] differ in length");
      for (std::size_t i = 0; i < t.size() && t[i] <= resume_t; ++i) run.resume->earlier.push_back({t[i], g[i]});
    }
    run.validate();
  }
  recording::PdeOutputSettings out{output,
                                         resume  ? io::StartMode::resume
                                         : force ? io::StartMode::force
                                                 : io::StartMode::fresh,
                                         field_every, checkpoint_interval, {{"command", "integrate"}, {"source", "python"}},
                                         {}};
  if (const auto stored = stored_run_options(model, spec)) out.checkpoint_extras = {{"cli_options", *stored}};
  out.validate();

  PythonCallbacks callbacks(std::move(observer));
  Collector collector(fields);
  PythonObserver python_observer(callbacks);
  recording::RecordedRun r;
  std::vector<io::TimeSeriesRow> rows;
  {
    py::gil_scoped_release release;
    r = recording::run_recorded(run, out, {&collector, &python_observer}, callbacks.stop_flag());
    rows = output.empty() ? std::move(collector.rows) : io::read_time_series(std::filesystem::path(output) / "time_series.csv");
  }
  auto summary = reports::to_json(run, r);
  if (!output.empty()) {  // as the CLI: the summary, with the directory, in DIR/summary.json
    summary["output"] = output;
    std::ofstream(std::filesystem::path(output) / "summary.json") << summary.dump(2) << '\n';
  }
  py::dict result = to_python(summary).cast<py::dict>();
  result["series"] = series_dict(rows);
  if (fields > 0) {
    py::dict f;
    const auto n = collector.field_t.size();
    f["t"] = to_numpy(std::move(collector.field_t));
    f["y"] = to_numpy(std::move(collector.y));
    f["sigma"] = to_numpy(std::move(collector.sigma), n);
    f["w"] = to_numpy(std::move(collector.w), n);
    f["gdot"] = to_numpy(std::move(collector.gdot), n);
    result["fields"] = f;
  }
  result["state"] = state_dict(run, r.outcome.final_state);
  result["checkpoint"] = r.record.checkpoint ? py::object(py::str(r.record.checkpoint->string())) : py::none();
  result["warnings"] = r.record.warnings;
  result["interrupt"] = callbacks.exception();
  return result;
}

}  // namespace

void bind_integrate(py::module_& m) {
  m.def("_integrate", &integrate, py::arg("model"), py::arg("run"), py::arg("output"), py::arg("resume"),
        py::arg("force"), py::arg("field_every"), py::arg("checkpoint_interval"), py::arg("fields"),
        py::arg("observer"), py::arg("resume_unknowns"), py::arg("resume_t"), py::arg("earlier_t"),
        py::arg("earlier_mean_gdot"));
}

}  // namespace rheochaos::python

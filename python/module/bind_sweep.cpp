// rheochaos.sweep: the `sweep` command — sweep::run_sweep (or merge_task_files) over the grid,
// rows into DIR/sweep.csv as they finish, resumable; the dict is the command's --json
// (reports/sweep_report.hpp). The sweep's workers are threads, so the run goes in a thread of
// its own while this (the calling, usually the main) thread waits with the GIL released and
// checks for signals every 0.1 s: Ctrl-C stops the sweep after the rows under way.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "lyapunov_args.hpp"
#include "python_callbacks.hpp"
#include "rheochaos/reports/sweep_report.hpp"
#include "rheochaos/sweep/sweep_run.hpp"
#include "run_spec.hpp"

namespace py = pybind11;

namespace rheochaos::python {
namespace {

py::dict row_dict(const sweep::Row& r) {
  py::dict d;
  d["task"] = r.task;
  d["point"] = r.point;
  d["ix"] = r.ix;
  d["iy"] = r.iy;
  d["seed"] = r.seed;
  d["phi"] = r.phi;
  d["sigma"] = r.sigma;
  d["gamma"] = r.gamma;
  d["length"] = r.length;
  d["initial"] = r.initial;
  d["status"] = r.status;
  d["class"] = r.kind;
  d["period"] = r.period;
  d["multiplicity"] = r.multiplicity;
  d["lambda1"] = r.lambda1;
  d["lambda1_err"] = r.lambda1_err;
  d["zero_one_K"] = r.zero_one_K;
  d["mean_gdot"] = r.mean_gdot;
  d["std_gdot"] = r.std_gdot;
  d["omega_peak"] = r.omega_peak;
  d["t_average"] = r.t_average;
  d["notes"] = r.notes;
  return d;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("_sweep_columns", [] { return sweep::row_columns(); });
  m.def(
      "_sweep",
      [](const model::ModelSpec& model, RunSpec spec, const LyapunovArgs& args, double sample_interval,
         std::optional<long> max_steps, const std::string& x, const std::string& y, int seeds,
         const std::string& output, bool resume, int task_index, int task_count, bool merge, int threads,
         py::object observer) {
        // As the command: each point's start is chosen by the sweep, so the base starts jammed
        // (valid everywhere) except under rate control; initial = jammed asks for jammed starts.
        const bool jammed = spec.initial == "jammed";
        if (spec.bc != "rate") spec.initial = "jammed";
        analysis::RunClassificationSettings classification;
        args.apply(classification.lyapunov);
        classification.sample_interval = sample_interval;
        if (max_steps) classification.lyapunov.integrator.max_steps = *max_steps;
        const sweep::Settings settings{
            to_run(model, spec),
            {sweep::parse_axis(x), y.empty() ? std::nullopt : std::optional(sweep::parse_axis(y)), seeds},
            classification,
            jammed ? sweep::Start::jammed : sweep::Start::flow_where_possible};
        sweep::Output out;
        out.directory = output;
        out.resume = resume;
        out.task_index = task_index;
        out.task_count = task_count;
        if (merge) return to_python(reports::to_json(sweep::merge_task_files(settings, out))).cast<py::dict>();
        settings.validate();
        out.validate();

        PythonCallbacks callbacks(std::move(observer));
        const auto row_observer = [&callbacks](const sweep::Row& row, std::size_t written, std::size_t total) {
          callbacks.call([&] {
            auto d = row_dict(row);
            d["rows_written"] = written;
            d["rows_total"] = total;
            return d;
          });
        };
        std::optional<sweep::Summary> summary;
        std::exception_ptr error;
        std::mutex mutex;
        std::condition_variable finished;
        bool done = false;
        std::thread worker([&] {
          try {
            summary = sweep::run_sweep(settings, out, threads, row_observer, callbacks.stop_flag());
          } catch (...) {
            error = std::current_exception();
          }
          const std::lock_guard lock(mutex);
          done = true;
          finished.notify_all();
        });
        for (;;) {
          {
            py::gil_scoped_release release;
            std::unique_lock lock(mutex);
            if (finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return done; })) break;
          }
          callbacks.check_signals();
        }
        worker.join();
        if (error) std::rethrow_exception(error);
        auto result = to_python(reports::to_json(*summary)).cast<py::dict>();
        result["interrupt"] = callbacks.exception();
        return result;
      },
      py::arg("model"), py::arg("run"), py::arg("lyapunov"), py::arg("sample_interval"), py::arg("max_steps"),
      py::arg("x"), py::arg("y"), py::arg("seeds"), py::arg("output"), py::arg("resume"), py::arg("task_index"),
      py::arg("task_count"), py::arg("merge"), py::arg("threads"), py::arg("observer"));
}

}  // namespace rheochaos::python

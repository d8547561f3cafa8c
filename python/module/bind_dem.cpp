// rheochaos.dem_shear, dem_stress, dem_flowcurve: the `dem shear`, `dem stress` and `dem
// flowcurve` commands — recording::run_recorded (the CLI's files, checkpoints and resume with a
// directory) with the GIL released; the dict is the command's --json (reports::to_json of the
// DemSummary) plus the samples as NumPy arrays.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <fstream>
#include <optional>

#include "bindings.hpp"
#include "json_to_python.hpp"
#include "numpy_arrays.hpp"
#include "python_callbacks.hpp"
#include "rheochaos/options/dem_options.hpp"
#include "rheochaos/recording/dem_files.hpp"
#include "rheochaos/recording/dem_recorded_run.hpp"
#include "rheochaos/reports/dem_reports.hpp"

namespace py = pybind11;

namespace rheochaos::python {
namespace {

namespace rec = rheochaos::recording;

// The commands' flags (long names with _), with their defaults: the library's DEM request, which
// the CLI fills too.
using DemArgs = options::DemRequest;

// The samples as columns, and the Python observer.
struct SampleObserver final : dem::Observer {
  explicit SampleObserver(PythonCallbacks& c) : callbacks(c) {}
  static constexpr const char* names[] = {"step", "time", "strain", "gamma_dot", "wall_velocity", "wall_displacement",
                                          "sigma_imposed", "sigma_xy", "sigma_xy_contact", "pressure", "coordination",
                                          "sliding_fraction", "point"};
  void on_sample(const dem::Simulation&, const dem::Sample& s) override {
    const double v[] = {static_cast<double>(s.step), s.time, s.strain, s.gamma_dot, s.wall_velocity,
                        s.wall_displacement, s.sigma_imposed, s.sigma_xy, s.sigma_xy_contact, s.pressure,
                        s.coordination, s.sliding_fraction, static_cast<double>(point)};
    for (std::size_t i = 0; i < std::size(names); ++i) columns[i].push_back(v[i]);
    callbacks.call([&v] {
      py::dict d;
      for (std::size_t i = 0; i < std::size(names); ++i) d[names[i]] = v[i];
      return d;
    });
  }
  void on_point(const dem::SteadyState&, std::size_t index) override { point = index + 1; }
  PythonCallbacks& callbacks;
  std::size_t point = 0;
  std::vector<double> columns[std::size(names)];
};

template <class P>
py::dict run_protocol(const DemArgs& a, const dem::Run<P>& run, const std::string& command, const std::string& output,
                      bool resume, bool force, py::object observer) {
  auto out = a.output_settings(output, command);
  out.resume = resume;
  out.force = force;
  PythonCallbacks callbacks(std::move(observer));
  SampleObserver samples(callbacks);
  std::optional<rec::DemRecordedRun> r;
  {
    py::gil_scoped_release release;
    r = rec::run_recorded(run, out, {&samples}, callbacks.stop_flag());
  }
  const auto j = reports::to_json(r->summary);
  if (!output.empty()) std::ofstream(std::filesystem::path(output) / "summary.json") << j.dump(2) << '\n';  // as the CLI
  auto result = to_python(j).cast<py::dict>();
  py::dict series;
  for (std::size_t i = 0; i < std::size(SampleObserver::names); ++i) {
    series[SampleObserver::names[i]] = to_numpy(std::move(samples.columns[i]));
  }
  result["series"] = series;
  result["warnings"] = r->summary.warnings;
  result["checkpoint"] = r->checkpoint ? py::object(py::str(r->checkpoint->string())) : py::none();
  result["interrupt"] = callbacks.exception();
  return result;
}

}  // namespace

void bind_dem(py::module_& m) {
  py::class_<DemArgs>(m, "DemArgs", "The dem commands' flags (see rheochaos.dem_shear).")
      .def(py::init<>())
      .def_readwrite("k", &DemArgs::k)
      .def_readwrite("eta", &DemArgs::eta)
      .def_property("mu", [](const DemArgs& a) { return a.system.contact.mu; },
                    [](DemArgs& a, double v) { a.system.contact.mu = v; })
      .def_property("clip_attractive", [](const DemArgs& a) { return a.system.contact.clip_attractive; },
                    [](DemArgs& a, bool v) { a.system.contact.clip_attractive = v; })
      .def_property("particles", [](const DemArgs& a) { return a.system.packing.particles; },
                    [](DemArgs& a, std::size_t v) { a.system.packing.particles = v; })
      .def_property("phi", [](const DemArgs& a) { return a.system.packing.phi; },
                    [](DemArgs& a, double v) { a.system.packing.phi = v; })
      .def_property("seed", [](const DemArgs& a) { return a.system.packing.seed; },
                    [](DemArgs& a, std::uint64_t v) { a.system.packing.seed = v; })
      .def_property("dt", [](const DemArgs& a) { return a.numerics.dt; }, [](DemArgs& a, double v) { a.numerics.dt = v; })
      .def_property("skin", [](const DemArgs& a) { return a.numerics.skin; },
                    [](DemArgs& a, double v) { a.numerics.skin = v; })
      .def_property("threads", [](const DemArgs& a) { return a.numerics.threads; },
                    [](DemArgs& a, int v) { a.numerics.threads = v; })
      .def_readwrite("input", &DemArgs::input)
      .def_property("sample_every", [](const DemArgs& a) { return a.output.sample_every; },
                    [](DemArgs& a, std::uint64_t v) { a.output.sample_every = v; })
      .def_property("checkpoint_every", [](const DemArgs& a) { return a.output.checkpoint_every; },
                    [](DemArgs& a, double v) { a.output.checkpoint_every = v; })
      .def_property("fields_every", [](const DemArgs& a) { return a.output.fields_every; },
                    [](DemArgs& a, double v) { a.output.fields_every = v; })
      .def_readwrite("blocks", &DemArgs::blocks)
      .def_readwrite("field_bins", &DemArgs::field_bins)
      .def_readwrite("map_cells", &DemArgs::map_cells)
      // dem shear
      .def_property("rate", [](const DemArgs& a) { return a.shear.rate; }, [](DemArgs& a, double v) { a.shear.rate = v; })
      .def_property("shear_strain", [](const DemArgs& a) { return a.shear.strain; },
                    [](DemArgs& a, double v) { a.shear.strain = v; })
      .def_property("shear_transient", [](const DemArgs& a) { return a.shear.transient_strain; },
                    [](DemArgs& a, double v) { a.shear.transient_strain = v; })
      // dem flowcurve
      .def_property("rates", [](const DemArgs& a) { return a.rates.rates; },
                    [](DemArgs& a, std::vector<double> v) { a.rates.rates = std::move(v); })
      .def_property("scan_strain", [](const DemArgs& a) { return a.rates.strain; },
                    [](DemArgs& a, double v) { a.rates.strain = v; })
      .def_property("scan_transient", [](const DemArgs& a) { return a.rates.transient_strain; },
                    [](DemArgs& a, double v) { a.rates.transient_strain = v; })
      .def_property("sigmas", [](const DemArgs& a) { return a.stresses.sigmas; },
                    [](DemArgs& a, std::vector<double> v) { a.stresses.sigmas = std::move(v); })
      .def_property("scan_feedback_time", [](const DemArgs& a) { return a.stresses.feedback_time; },
                    [](DemArgs& a, double v) { a.stresses.feedback_time = v; })
      .def_property("scan_control_every", [](const DemArgs& a) { return a.stresses.control_every; },
                    [](DemArgs& a, std::uint64_t v) { a.stresses.control_every = v; })
      .def_property("time_per_point", [](const DemArgs& a) { return a.stresses.time_per_point; },
                    [](DemArgs& a, double v) { a.stresses.time_per_point = v; })
      .def_property("scan_initial_rate", [](const DemArgs& a) { return a.stresses.initial_rate; },
                    [](DemArgs& a, double v) { a.stresses.initial_rate = v; })
      // dem stress
      .def_property("sigma", [](const DemArgs& a) { return a.drive.value; }, [](DemArgs& a, double v) { a.drive.value = v; })
      .def_readwrite("drive", &DemArgs::drive_kind)
      .def_property("sigma_final", [](const DemArgs& a) { return a.drive.final_value; },
                    [](DemArgs& a, double v) { a.drive.final_value = v; })
      .def_property("t_change", [](const DemArgs& a) { return a.drive.t_change; },
                    [](DemArgs& a, double v) { a.drive.t_change = v; })
      .def_property("ramp_duration", [](const DemArgs& a) { return a.drive.duration; },
                    [](DemArgs& a, double v) { a.drive.duration = v; })
      .def_property("cycles", [](const DemArgs& a) { return a.drive.cycles; }, [](DemArgs& a, int v) { a.drive.cycles = v; })
      .def_property("amplitude", [](const DemArgs& a) { return a.drive.amplitude; },
                    [](DemArgs& a, double v) { a.drive.amplitude = v; })
      .def_property("angular_frequency", [](const DemArgs& a) { return a.drive.angular_frequency; },
                    [](DemArgs& a, double v) { a.drive.angular_frequency = v; })
      .def_property("t_end", [](const DemArgs& a) { return a.walls.t_end; }, [](DemArgs& a, double v) { a.walls.t_end = v; })
      .def_property("layer", [](const DemArgs& a) { return a.walls.layer; }, [](DemArgs& a, double v) { a.walls.layer = v; })
      .def_property("wall_mass", [](const DemArgs& a) { return a.walls.wall_mass; },
                    [](DemArgs& a, double v) { a.walls.wall_mass = v; })
      .def_property("feedback_time", [](const DemArgs& a) { return a.feedback.feedback_time; },
                    [](DemArgs& a, double v) { a.feedback.feedback_time = v; })
      .def_property("control_every", [](const DemArgs& a) { return a.feedback.control_every; },
                    [](DemArgs& a, std::uint64_t v) { a.feedback.control_every = v; })
      .def_property("initial_rate", [](const DemArgs& a) { return a.feedback.initial_rate; },
                    [](DemArgs& a, double v) { a.feedback.initial_rate = v; });

  m.def(
      "_dem",
      [](const std::string& command, const DemArgs& a, const std::string& output, bool resume, bool force,
         py::object observer) {
        if (command == "shear") return run_protocol(a, a.make_run(a.shear), command, output, resume, force, observer);
        if (command == "flowcurve") {
          if (!a.stresses.sigmas.empty()) return run_protocol(a, a.make_run(a.stresses), command, output, resume, force, observer);
          return run_protocol(a, a.make_run(a.rates), command, output, resume, force, observer);
        }
        if (command == "stress") {
          if (a.feedback.feedback_time > 0.0) {
            return run_protocol(a, a.make_run(a.feedback_protocol()), command, output, resume, force, observer);
          }
          return run_protocol(a, a.make_run(a.walls_protocol()), command, output, resume, force, observer);
        }
        throw std::invalid_argument("dem command '" + command + "' is not shear | flowcurve | stress");
      },
      py::arg("command"), py::arg("args"), py::arg("output"), py::arg("resume"), py::arg("force"), py::arg("observer"));

  m.def(
      "_dem_export_lammps",
      [](DemArgs a, const std::string& output, std::optional<double> rate, std::optional<double> strain,
         std::optional<std::uint64_t> thermo_every, std::optional<double> sigma, std::optional<double> t_end,
         std::optional<double> layer, std::optional<double> sigma_final, std::optional<double> t_change) {
        if (output.empty()) throw std::invalid_argument("export_lammps needs output=DIR");
        auto& l = a.lammps;
        l.rate = rate.value_or(l.rate);
        l.strain = strain.value_or(l.strain);
        l.thermo_every = thermo_every.value_or(l.thermo_every);
        l.sigma = sigma;
        l.t_end = t_end.value_or(l.t_end);
        l.layer = layer.value_or(l.layer);
        l.sigma_final = sigma_final;
        l.t_change = t_change.value_or(l.t_change);
        const auto run = a.make_run(dem::ShearProtocol{});
        return to_python(reports::to_json(rec::export_lammps_files(output, run.system, run.numerics, l)));
      },
      py::arg("args"), py::arg("output"), py::arg("rate"), py::arg("strain"), py::arg("thermo_every"), py::arg("sigma"),
      py::arg("t_end"), py::arg("layer"), py::arg("sigma_final") = py::none(), py::arg("t_change") = py::none());

  m.def(
      "_dem_lammps_thermo",
      [](const std::string& log, double transient, int blocks, const std::string& output) {
        const auto thermo = rec::read_lammps_thermo(log, transient, blocks, output);
        const auto j = reports::to_json(thermo);
        if (!output.empty()) std::ofstream(std::filesystem::path(output) / "summary.json") << j.dump(2) << '\n';  // as the CLI
        auto result = to_python(j).cast<py::dict>();
        py::dict table;
        for (std::size_t c = 0; c < thermo.table.columns.size(); ++c) {
          std::vector<double> column;
          for (const auto& row : thermo.table.rows) column.push_back(row.at(c));
          table[py::str(thermo.table.columns[c])] = to_numpy(std::move(column));
        }
        result["table"] = table;
        result["warnings"] = thermo.summary.warnings;
        return result;
      },
      py::arg("log"), py::arg("transient"), py::arg("blocks"), py::arg("output"));
}

}  // namespace rheochaos::python

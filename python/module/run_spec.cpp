#include "run_spec.hpp"

#include <cmath>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/profile_file.hpp"
#include "rheochaos/options/option_file.hpp"
#include "rheochaos/options/run_options.hpp"

namespace py = pybind11;

namespace rheochaos::python {
RunSpec::RunSpec() {
  const pde::Run run;
  const auto& p = run.problem;
  phi = p.phi;
  sigma = p.drive.value;
  plate_mass = p.plate_mass;
  rate = p.rate;
  length = run.grid.length;
  amplitude = p.initial.perturbation.amplitude;
  rtol = run.solver.rtol;
  atol = run.solver.atol;
  max_step = run.solver.max_step;
  t_end = run.output.t_end;
  output_interval = run.output.interval;
  mode = p.initial.perturbation.mode;
  points = run.grid.points;
  krylov_dimension = run.solver.krylov_dimension;
  seed = p.initial.perturbation.seed;
  bc = model::to_string(p.bc);
  initial = p.initial.state == pde::InitialState::jammed ? "jammed" : "flow";
  perturbation = pde::to_string(p.initial.perturbation.kind);
  scheme = pde::to_string(run.grid.scheme);
  integrator = pde::to_string(run.solver.integrator);
  linear_solver = pde::to_string(run.solver.linear_solver);
}

pde::Run to_run(const model::ModelSpec& model, const RunSpec& s) {
  // Every number finite, as the CLI's flags (rate: NaN is "not given").
  for (const auto& [name, value] : {std::pair{"phi", s.phi}, {"sigma", s.sigma}, {"plate_mass", s.plate_mass},
                                    {"length", s.length}, {"amplitude", s.amplitude}, {"rtol", s.rtol},
                                    {"atol", s.atol}, {"max_step", s.max_step}, {"t_end", s.t_end},
                                    {"output_interval", s.output_interval}}) {
    base::require_finite(name, value);
  }
  if (!std::isnan(s.rate)) base::require_finite("rate", s.rate);
  pde::Run run;
  auto& p = run.problem;
  p.model = model.build();
  p.phi = s.phi;
  p.drive = base::Drive::constant(s.sigma);
  p.bc = model::parse_boundary_condition(s.bc);
  if (p.bc == model::BoundaryCondition::periodic_rate && std::isnan(s.rate)) {
    throw std::invalid_argument("bc rate needs rate (the imposed mean strain rate)");
  }
  p.rate = s.rate;
  p.plate_mass = s.plate_mass;
  run.grid.length = s.length;
  run.grid.points = s.points;
  run.grid.scheme = pde::parse_scheme(s.scheme);
  run.solver.integrator = pde::parse_integrator(s.integrator);
  run.solver.linear_solver = pde::parse_linear_solver(s.linear_solver);
  run.solver.krylov_dimension = s.krylov_dimension;
  run.solver.rtol = s.rtol;
  run.solver.atol = s.atol;
  run.solver.max_step = s.max_step;
  run.output.t_end = s.t_end;
  run.output.interval = s.output_interval;
  auto& perturbation = p.initial.perturbation;
  perturbation.kind = pde::parse_perturbation_kind(s.perturbation);
  perturbation.amplitude = s.amplitude;
  perturbation.mode = s.mode;
  perturbation.seed = s.seed;
  if (s.initial == "flow" || s.initial == "jammed") {
    p.initial.state = s.initial == "flow" ? pde::InitialState::stationary_flow : pde::InitialState::jammed;
  } else {
    p.initial.state = pde::InitialState::profile;
    io::Profile profile;
    try {
      profile = io::read_profile(s.initial, run.grid.make_grid(p.bc, p.plate_mass)->nodes());
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());  // an unreadable profile is bad input, as for the CLI
    }
    p.initial.sigma = std::move(profile.sigma);
    p.initial.w = std::move(profile.w);
  }
  run.validate();
  return run;
}

std::optional<std::string> stored_run_options(const model::ModelSpec& model, const RunSpec& s) {
  if (model.law == "table") return std::nullopt;
  options::RunRequest request;
  options::RecordingRequest recording;
  options::OptionTable table;
  options::add_run_options(table, request);
  options::add_recording_options(table, request.run.output, recording);
  const auto number = [&table](const char* name, double value) { table.set(name, {base::format_value(value)}); };
  const auto text = [&table](const char* name, const std::string& value) { table.set(name, {value}); };
  for (const auto& [name, value] : {std::pair{"phi", s.phi}, {"sigma", s.sigma}, {"plate-mass", s.plate_mass},
                                    {"length", s.length}, {"amplitude", s.amplitude}, {"rtol", s.rtol},
                                    {"atol", s.atol}, {"max-step", s.max_step}, {"t-end", s.t_end},
                                    {"output-interval", s.output_interval}, {"b", model.b}, {"c", model.c},
                                    {"gamma", model.Gamma}, {"a-c", model.a_c}, {"phi-c", model.phi_c},
                                    {"phi-sigma", model.phi_sigma}, {"phi-eta", model.phi_eta}, {"beta", model.beta}}) {
    number(name, value);
  }
  if (model.brake_width) number("brake-width", *model.brake_width);
  if (!std::isnan(s.rate)) number("rate", s.rate);
  if (model.a) number("a", *model.a);
  for (const auto& [name, value] : {std::pair{"bc", s.bc}, {"initial", s.initial}, {"perturbation", s.perturbation},
                                    {"scheme", s.scheme}, {"integrator", s.integrator},
                                    {"linear-solver", s.linear_solver}, {"negative-stress", model.negative_stress},
                                    {"relaxation", model.relaxation}}) {
    text(name, value);
  }
  if (!model.law.empty()) text("law", model.law);
  for (const auto& [name, value] : {std::pair{"mode", s.mode}, {"points", s.points}, {"krylov-dimension", s.krylov_dimension}}) {
    table.set(name, {std::to_string(value)});
  }
  table.set("seed", {std::to_string(s.seed)});
  return options::given_options(table, {});
}

void bind_run_spec(py::module_& m) {
  py::class_<RunSpec>(m, "RunSpec", "One model run as the integrate command's run flags state it.")
      .def(py::init<>())
      .def_readwrite("phi", &RunSpec::phi)
      .def_readwrite("sigma", &RunSpec::sigma)
      .def_readwrite("bc", &RunSpec::bc)
      .def_readwrite("plate_mass", &RunSpec::plate_mass)
      .def_readwrite("rate", &RunSpec::rate)
      .def_readwrite("length", &RunSpec::length)
      .def_readwrite("t_end", &RunSpec::t_end)
      .def_readwrite("initial", &RunSpec::initial)
      .def_readwrite("perturbation", &RunSpec::perturbation)
      .def_readwrite("amplitude", &RunSpec::amplitude)
      .def_readwrite("mode", &RunSpec::mode)
      .def_readwrite("seed", &RunSpec::seed)
      .def_readwrite("points", &RunSpec::points)
      .def_readwrite("scheme", &RunSpec::scheme)
      .def_readwrite("integrator", &RunSpec::integrator)
      .def_readwrite("linear_solver", &RunSpec::linear_solver)
      .def_readwrite("krylov_dimension", &RunSpec::krylov_dimension)
      .def_readwrite("rtol", &RunSpec::rtol)
      .def_readwrite("atol", &RunSpec::atol)
      .def_readwrite("max_step", &RunSpec::max_step)
      .def_readwrite("output_interval", &RunSpec::output_interval)
      .def("validate", [](const RunSpec& s, const model::ModelSpec& spec) { (void)to_run(spec, s); },
           py::arg("model"), "Raises ValueError naming the first bad setting.");
}

}  // namespace rheochaos::python

#include "run_options.hpp"

#include <cmath>
#include <type_traits>

#include "cli_support.hpp"
#include "rheochaos/io/profile_file.hpp"

namespace rheochaos::cli {

void add_run_options(CLI::App& app, RunOptions& o) {
  add_model_options(app, o.model);
  std::string group;
  const auto add = [&](const std::string& name, auto& value, const std::string& what) {
    auto* option = app.add_option(name, value, what)->capture_default_str()->group(group);
    if constexpr (std::is_floating_point_v<std::remove_reference_t<decltype(value)>>) option->check(Finite);
    return option;
  };
  const auto one_of = [](std::vector<std::string> names) { return CLI::IsMember(std::move(names)); };
  auto& problem = o.run.problem;
  auto& perturbation = problem.initial.perturbation;
  group = "Run";
  add("--phi", problem.phi, "Packing fraction");
  add("--sigma", problem.drive.value, "Imposed stress sigma_0 (walls, top, plate; rate: initial hint)");
  add("--bc", o.bc, "Boundary condition: walls | top | plate | rate")->check(one_of({"walls", "top", "plate", "rate"}));
  add("--plate-mass", problem.plate_mass, "Top plate mass per unit area (bc plate, > 0)");
  add("--rate", problem.rate, "Imposed mean strain rate (bc rate, > 0)");
  add("--length", o.run.grid.length, "System size L (> 0)");
  add("--initial", o.initial, "Initial state: flow | jammed | FILE (fields.h5 or table of [y,] sigma, w)");
  add("--perturbation", o.perturbation, "Initial perturbation of sigma: random | mode | none")
      ->check(one_of({"random", "mode", "none"}));
  add("--amplitude", perturbation.amplitude, "Perturbation amplitude (stress units)");
  add("--mode", perturbation.mode, "Mode number m of --perturbation mode (>= 1)");
  add("--seed", perturbation.seed, "Seed of --perturbation random");
  group = "Numerics";
  add("--points", o.run.grid.points, "Grid nodes");
  add("--scheme", o.scheme, "Discretisation: fd2 | fd4 | spectral")->check(one_of({"fd2", "fd4", "spectral"}));
  add("--integrator", o.integrator, "cvode (BDF on the ODE form) | ida (residual form)")->check(one_of({"cvode", "ida"}));
  add("--linear-solver", o.linear_solver, "Newton's linear solver: auto (band for fd, dense for spectral) | band | dense | gmres")
      ->check(one_of({"auto", "band", "dense", "gmres"}));
  add("--krylov-dimension", o.run.solver.krylov_dimension, "GMRES subspace size (--linear-solver gmres)");
  add("--rtol", o.run.solver.rtol, "Relative tolerance");
  add("--atol", o.run.solver.atol, "Absolute tolerance");
  add("--max-step", o.run.solver.max_step, "Largest internal step (0: unlimited)");
}

void add_lyapunov_options(CLI::App& app, analysis::LyapunovSettings& s) {
  const std::string group = "Lyapunov";
  app.add_option("--transient", s.transient, "Time integrated and discarded first")->check(Finite)->capture_default_str()->group(group);
  app.add_option("--t-max", s.max_time, "Longest averaging time")->check(Finite)->capture_default_str()->group(group);
  app.add_option("--t-min", s.min_time, "Shortest averaging time")->check(Finite)->capture_default_str()->group(group);
  app.add_option("--tolerance", s.relative_tolerance, "Stop when every error <= max(tolerance |lambda|, absolute tolerance)")
      ->check(Finite)->capture_default_str()->group(group);
  app.add_option("--absolute-tolerance", s.absolute_tolerance, "See --tolerance")->check(Finite)->capture_default_str()->group(group);
  app.add_option("--qr-interval", s.qr_interval, "Time between re-orthonormalisations (0: chosen in the transient)")
      ->check(Finite)->capture_default_str()->group(group);
  app.add_option("--blocks", s.blocks, "Batch means for the error bars (>= 2)")->capture_default_str()->group(group);
}

void add_progress_option(CLI::App& app, std::string& mode, const std::string& group) {
  app.add_option("--progress", mode, "Progress bar on stderr: auto (if a terminal) | always | never")
      ->check(CLI::IsMember({"auto", "always", "never"}))->capture_default_str()->group(group);
}

void take_last_values(CLI::App& app) {
  for (auto* option : app.get_options()) option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

pde::Run RunOptions::build() const {
  pde::Run out = run;
  auto& p = out.problem;
  p.model = model.build();
  p.bc = model::parse_boundary_condition(bc);
  if (p.bc == model::BoundaryCondition::periodic_rate && std::isnan(p.rate)) {
    throw std::invalid_argument("--bc rate needs --rate (the imposed mean strain rate)");
  }
  out.grid.scheme = pde::parse_scheme(scheme);
  out.solver.integrator = pde::parse_integrator(integrator);
  out.solver.linear_solver = pde::parse_linear_solver(linear_solver);
  p.initial.perturbation.kind = pde::parse_perturbation_kind(perturbation);
  if (initial == "flow" || initial == "jammed") {
    p.initial.state = initial == "flow" ? pde::InitialState::stationary_flow : pde::InitialState::jammed;
  } else {
    p.initial.state = pde::InitialState::profile;
    auto profile = io::read_profile(initial, out.grid.make_grid(p.bc, p.plate_mass)->nodes());
    p.initial.sigma = std::move(profile.sigma);
    p.initial.w = std::move(profile.w);
  }
  out.validate();
  return out;
}

}  // namespace rheochaos::cli

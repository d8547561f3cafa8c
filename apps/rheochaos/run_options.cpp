#include "run_options.hpp"

#include <cmath>

#include "rheochaos/base/drive.hpp"

#include "cli_support.hpp"

namespace rheochaos::cli {

void add_run_options(CLI::App& app, RunOptions& o) {
  add_model_options(app, o.model);
  const std::string physics = "Run", numerics = "Numerics";
  app.add_option("--phi", o.phi, "Packing fraction")->check(Finite)->capture_default_str()->group(physics);
  app.add_option("--sigma", o.sigma, "Imposed stress sigma_0 (walls, top, plate; rate: initial hint)")
      ->check(Finite)->capture_default_str()->group(physics);
  app.add_option("--bc", o.bc, "Boundary condition: walls | top | plate | rate")
      ->check(CLI::IsMember({"walls", "top", "plate", "rate"}))->capture_default_str()->group(physics);
  app.add_option("--plate-mass", o.plate_mass, "Top plate mass per unit area (bc plate, > 0)")
      ->check(Finite)->capture_default_str()->group(physics);
  app.add_option("--rate", o.rate, "Imposed mean strain rate (bc rate, > 0)")->check(Finite)->group(physics);
  app.add_option("--length", o.length, "System size L (> 0)")->check(Finite)->capture_default_str()->group(physics);
  app.add_option("--initial", o.initial, "Initial state: flow | jammed")
      ->check(CLI::IsMember({"flow", "jammed"}))->capture_default_str()->group(physics);
  app.add_option("--perturbation", o.perturbation, "Initial perturbation of sigma: random | mode | none")
      ->check(CLI::IsMember({"random", "mode", "none"}))->capture_default_str()->group(physics);
  app.add_option("--amplitude", o.amplitude, "Perturbation amplitude (stress units)")
      ->check(Finite)->capture_default_str()->group(physics);
  app.add_option("--mode", o.mode, "Mode number m of --perturbation mode (>= 1)")->capture_default_str()->group(physics);
  app.add_option("--seed", o.seed, "Seed of --perturbation random")->capture_default_str()->group(physics);
  app.add_option("--points", o.points, "Grid nodes")->capture_default_str()->group(numerics);
  app.add_option("--scheme", o.scheme, "Discretisation: fd2 | fd4 | spectral")
      ->check(CLI::IsMember({"fd2", "fd4", "spectral"}))->capture_default_str()->group(numerics);
  app.add_option("--rtol", o.rtol, "Relative tolerance")->check(Finite)->capture_default_str()->group(numerics);
  app.add_option("--atol", o.atol, "Absolute tolerance")->check(Finite)->capture_default_str()->group(numerics);
  app.add_option("--max-step", o.max_step, "Largest internal step (0: unlimited)")
      ->check(Finite)->capture_default_str()->group(numerics);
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

pde::Run RunOptions::build() const {
  pde::Run run;
  auto& problem = run.problem;
  problem.model = model.build();
  problem.phi = phi;
  problem.drive = base::Drive::constant(sigma);
  problem.bc = model::parse_boundary_condition(bc);
  if (problem.bc == model::BoundaryCondition::periodic_rate && std::isnan(rate)) {
    throw std::invalid_argument("--bc rate needs --rate (the imposed mean strain rate)");
  }
  problem.rate = rate;
  problem.plate_mass = plate_mass;
  run.grid.length = length;
  run.grid.points = points;
  run.grid.scheme = pde::parse_scheme(scheme);
  run.solver.rtol = rtol;
  run.solver.atol = atol;
  run.solver.max_step = max_step;
  problem.initial.state = initial == "jammed" ? pde::InitialState::jammed : pde::InitialState::stationary_flow;
  auto& p = problem.initial.perturbation;
  p.kind = perturbation == "random" ? pde::PerturbationKind::random
           : perturbation == "mode" ? pde::PerturbationKind::mode
                                    : pde::PerturbationKind::none;
  p.amplitude = amplitude;
  p.seed = seed;
  p.mode = mode;
  run.validate();
  return run;
}

}  // namespace rheochaos::cli

#include "rheochaos/options/run_options.hpp"

#include <cmath>

#include "rheochaos/base/validation.hpp"

#include "rheochaos/io/profile_file.hpp"

namespace rheochaos::options {

void add_run_options(OptionTable& t, RunRequest& r) {
  add_model_options(t, r.model);
  auto& problem = r.run.problem;
  auto& perturbation = problem.initial.perturbation;
  auto& solver = r.run.solver;
  t.group("Run");
  t.number("phi", problem.phi, "Packing fraction");
  t.number("sigma", problem.drive.value, "Imposed stress sigma_0 (walls, top, plate; rate: initial hint)");
  t.text("bc", r.bc, "Boundary condition: walls | top | plate | rate", {"walls", "top", "plate", "rate"});
  t.number("plate-mass", problem.plate_mass, "Top plate mass per unit area (bc plate, > 0)");
  t.number("rate", problem.rate, "Imposed mean strain rate (bc rate, > 0)").shown_default.clear();
  t.number("length", r.run.grid.length, "System size L (> 0)");
  t.text("initial", r.initial, "Initial state: flow | jammed | FILE (fields.h5 or table of [y,] sigma, w)");
  t.text("perturbation", r.perturbation, "Initial perturbation of sigma: random | mode | none",
         {"random", "mode", "none"});
  t.number("amplitude", perturbation.amplitude, "Perturbation amplitude (stress units)");
  t.integer("mode", perturbation.mode, "Mode number m of --perturbation mode (>= 1)");
  t.integer("seed", perturbation.seed, "Seed of --perturbation random");
  t.group("Numerics");
  t.integer("points", r.run.grid.points, "Grid nodes");
  t.text("scheme", r.scheme, "Discretisation: fd2 | fd4 | spectral", {"fd2", "fd4", "spectral"});
  t.text("integrator", r.integrator, "cvode (BDF on the ODE form) | ida (residual form)", {"cvode", "ida"});
  t.text("linear-solver", r.linear_solver,
         "Newton's linear solver: auto (band for fd, dense for spectral) | band | dense | gmres",
         {"auto", "band", "dense", "gmres"});
  t.integer("krylov-dimension", solver.krylov_dimension, "GMRES subspace size (--linear-solver gmres)");
  t.number("rtol", solver.rtol, "Relative tolerance");
  t.number("atol", solver.atol, "Absolute tolerance");
  t.number("max-step", solver.max_step, "Largest internal step (0: unlimited)");
}

void add_lyapunov_options(OptionTable& t, analysis::LyapunovSettings& s) {
  t.group("Lyapunov");
  t.number("transient", s.transient, "Time integrated and discarded first");
  t.number("t-max", s.max_time, "Longest averaging time");
  t.number("t-min", s.min_time, "Shortest averaging time");
  t.number("tolerance", s.relative_tolerance,
           "Stop when every error <= max(tolerance |lambda|, absolute tolerance)");
  t.number("absolute-tolerance", s.absolute_tolerance, "See --tolerance");
  t.number("qr-interval", s.qr_interval, "Time between re-orthonormalisations (0: chosen in the transient)");
  t.integer("blocks", s.blocks, "Batch means for the error bars (>= 2)");
}

void add_recording_options(OptionTable& t, pde::OutputSchedule& schedule, RecordingRequest& r) {
  t.group("Run");
  t.number("t-end", schedule.t_end, "Final time (> 0; a --resume may extend it)");
  t.group("Output");
  t.number("output-interval", schedule.interval, "Time between output rows");
  t.integer("field-every", r.output.field_every, "Write every k-th output row to fields.h5 (0: no field file)");
  t.number("checkpoint-interval", r.output.checkpoint_interval, "Wall-clock seconds between checkpoints");
  t.flag("resume", r.resume,
         "Continue the run in --output DIR from its checkpoint, with its options (flags given must agree, except a "
         "later --t-end, which extends it)");
  t.flag("force", r.force, "Start over in an --output DIR that already holds a run");
}

io::StartMode RecordingRequest::start_mode() const {
  base::require_positive("--checkpoint-interval", output.checkpoint_interval);
  if (output.field_every < 0) {
    throw std::invalid_argument("--field-every = " + std::to_string(output.field_every) + " must be >= 0");
  }
  if (resume && force) throw std::invalid_argument("--resume and --force exclude each other");
  if (resume && output.directory.empty()) throw std::invalid_argument("--resume needs --output DIR");
  return resume ? io::StartMode::resume : force ? io::StartMode::force : io::StartMode::fresh;
}

void add_progress_option(OptionTable& t, std::string& mode) {
  t.text("progress", mode, "Progress bar on stderr: auto (if a terminal) | always | never", {"auto", "always", "never"});
}

pde::Run RunRequest::build() const {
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

}  // namespace rheochaos::options

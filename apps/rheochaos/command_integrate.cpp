// rheochaos integrate: implicit time integration of the 1D σ–w model — parses the options into a
// pde::Run and calls recording::run_recorded (files, checkpoints, resume) with a progress bar
// and the stop signals; prints the summary.
//
//   ∂ₜγ̇ = ∂ᵧ²σ,   γ̇ = γ̇₀(σ) − w,   ∂ₜw = −(γ̇/Γ)(w − bσ)        (paper, Eq. 3)
//
// Files in --output DIR (recording/pde_recorder.hpp; formats: notes/io-formats.md):
// time_series.csv, fields.h5, checkpoint.h5 (which also keeps the options given, so --resume
// needs no other flag) and summary.json.
//
// Exit codes: 0 done; 2 bad input (nothing written); 1 the integration failed (what was
// written so far is intact, the last good state checkpointed); 130 stopped by SIGINT (143:
// SIGTERM) or --stop-after, after writing a checkpoint — continue with --resume.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <type_traits>

#include "commands.hpp"
#include "model_options.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/profile_file.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/recording/pde_recorded_run.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

using base::format_value;

// Numbers go straight into the run; names are parsed by the library.
struct IntegrateOptions {
  CommonOptions common;
  ModelOptions model;
  pde::Run run;
  std::string scheme = "fd2", bc = "walls", integrator = "cvode", linear_solver = "auto";
  std::string initial = "flow";  // flow | jammed | FILE
  std::string perturbation = "random", progress = "auto";
  double checkpoint_interval = 60.0;  // wall-clock seconds
  int field_every = 1;  // every k-th output row goes to fields.h5; 0: no field file
  int stop_after = 0;   // test hook: behave as if SIGINT arrived after this many new output rows
  bool resume = false, force = false;
};

// Options that do not belong to the run (not stored in its checkpoint, not taken from it).
const std::vector<std::string> not_stored{"output", "resume", "force", "json", "progress", "stop-after"};

pde::Run make_run(const IntegrateOptions& o) {
  pde::Run run = o.run;
  auto& p = run.problem;
  p.model = o.model.build();
  p.bc = model::parse_boundary_condition(o.bc);
  if (p.bc == model::BoundaryCondition::periodic_rate && std::isnan(p.rate)) {
    throw std::invalid_argument("--bc rate needs --rate (the imposed mean strain rate)");
  }
  run.grid.scheme = pde::parse_scheme(o.scheme);
  run.solver.integrator = pde::parse_integrator(o.integrator);
  run.solver.linear_solver = pde::parse_linear_solver(o.linear_solver);
  p.initial.perturbation.kind = o.perturbation == "random" ? pde::PerturbationKind::random
                                : o.perturbation == "mode" ? pde::PerturbationKind::mode
                                                           : pde::PerturbationKind::none;
  if (o.initial == "flow" || o.initial == "jammed") {
    p.initial.state = o.initial == "flow" ? pde::InitialState::stationary_flow : pde::InitialState::jammed;
  } else {
    p.initial.state = pde::InitialState::profile;
    auto profile = io::read_profile(o.initial, run.grid.make_grid(p.bc, p.plate_mass)->nodes());
    p.initial.sigma = std::move(profile.sigma);
    p.initial.w = std::move(profile.w);
  }
  return run;
}

// The options a checkpoint of this command stored, if it has them (rheochaos ≥ 0.3).
std::optional<std::string> stored_options(const std::filesystem::path& checkpoint) {
  try {
    const auto value = io::find_attribute(io::load_checkpoint(checkpoint).run, "cli_options");
    if (value) return io::to_text(*value);
  } catch (const std::runtime_error&) {
  }  // the recorder says why it cannot resume
  return std::nullopt;
}

// The progress bar and the --stop-after test hook.
struct CliObserver final : pde::Observer {
  CliObserver(const IntegrateOptions& o, StopSignals& s) : options(o), signals(s) {}
  void on_start(const pde::RunInfo& info) override {
    const auto mode = options.progress == "always"  ? io::ProgressBar::Mode::always
                      : options.progress == "never" ? io::ProgressBar::Mode::never
                                                    : io::ProgressBar::Mode::automatic;
    bar = std::make_unique<io::ProgressBar>(info.t0, info.run.output.t_end, stderr, mode);
  }
  void on_output(const pde::Snapshot& s) override {
    bar->update(s.t);
    if (options.stop_after > 0 && ++rows >= options.stop_after) signals.request();
  }
  void on_finish(const pde::RunOutcome&) override { bar->finish(); }
  const IntegrateOptions& options;
  StopSignals& signals;
  std::unique_ptr<io::ProgressBar> bar;
  int rows = 0;
};

int run(CLI::App& app, IntegrateOptions& o) {
  const std::filesystem::path dir = o.common.output_dir;
  base::require_positive("--checkpoint-interval", o.checkpoint_interval);
  if (o.field_every < 0) throw std::invalid_argument("--field-every = " + std::to_string(o.field_every) + " must be >= 0");
  if (o.stop_after < 0) throw std::invalid_argument("--stop-after must be >= 0");
  if (o.resume && o.force) throw std::invalid_argument("--resume and --force exclude each other");
  if (o.resume && dir.empty()) throw std::invalid_argument("--resume needs --output DIR");
  std::optional<std::string> stored;
  if (o.resume && (stored = stored_options(dir / "checkpoint.h5"))) apply_given_options(app, *stored, "checkpoint options");

  const pde::Run run = make_run(o);
  recording::PdeOutputSettings out{dir,
                                   o.resume  ? io::StartMode::resume
                                   : o.force ? io::StartMode::force
                                             : io::StartMode::fresh,
                                   o.field_every, o.checkpoint_interval, {{"command", "integrate"}},
                                   {{"cli_options", given_options(app, not_stored)}}};
  StopSignals signals;
  CliObserver cli(o, signals);
  recording::RecordedRun r;
  try {
    r = recording::run_recorded(run, out, {&cli}, signals.flag());
  } catch (const io::DifferentRunError& e) {
    if (!o.resume || stored) throw;
    throw io::DifferentRunError(std::string(e.what()) + " (its rheochaos did not store the options: give the run's own)");
  }
  for (const auto& warning : r.record.warnings) std::cerr << "rheochaos: warning: " << warning << '\n';
  const auto& outcome = r.outcome;
  if (outcome.status == pde::RunStatus::failed) {
    std::string saved;
    if (r.record.checkpoint) {
      saved = "; the last good state (t = " + format_value(outcome.final_state.t) + ") is in " + r.record.checkpoint->string();
    }
    throw std::runtime_error(outcome.reason + saved);
  }

  const bool stopped = outcome.status == pde::RunStatus::stopped;
  auto j = reports::to_json(run, r);
  if (!dir.empty()) {
    j["output"] = dir.string();
    std::ofstream(dir / "summary.json") << j.dump(2) << '\n';
  }
  if (o.common.json) {
    print_json(j);
  } else {
    const auto& stats = outcome.statistics;
    std::printf("t = %s%s, <gdot> over the second half = %s +- %s (%ld samples), %lld steps, %lld rhs evaluations\n",
                format_value(outcome.t_reached).c_str(), stopped ? " (stopped)" : "", format_value(stats.mean_gdot).c_str(),
                format_value(stats.std_gdot).c_str(), stats.samples, static_cast<long long>(r.record.totals.steps),
                static_cast<long long>(r.record.totals.rhs_evals));
    if (!dir.empty()) std::printf("results written to %s\n", dir.c_str());
  }
  if (!stopped) return 0;
  std::cerr << "rheochaos: stopped at t = " << format_value(outcome.t_reached) << "; "
            << (dir.empty() ? "no --output: no checkpoint"
                            : "checkpoint written to " + (dir / "checkpoint.h5").string() + " (continue with --resume)")
            << '\n';
  return signals.exit_code();
}

}  // namespace

void register_integrate(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<IntegrateOptions>();
  auto& o = *options;
  auto* sub = app.add_subcommand("integrate", "Integrate the 1D sigma-w model in time (CVODE or IDA)");
  add_common_options(*sub, o.common);
  add_model_options(*sub, o.model);
  std::string group;
  const auto add = [&](const std::string& name, auto& value, const std::string& what) {
    auto* option = sub->add_option(name, value, what)->capture_default_str()->group(group);
    if constexpr (std::is_floating_point_v<std::remove_reference_t<decltype(value)>>) option->check(Finite);
    return option;
  };
  const auto one_of = [](std::vector<std::string> names) { return CLI::IsMember(std::move(names)); };
  group = "Run";
  add("--phi", o.run.problem.phi, "Packing fraction");
  add("--sigma", o.run.problem.drive.value, "Imposed stress sigma_0 (walls, top, plate; rate: initial hint)");
  add("--bc", o.bc, "Boundary condition: walls | top | plate | rate")->check(one_of({"walls", "top", "plate", "rate"}));
  add("--plate-mass", o.run.problem.plate_mass, "Top plate mass per unit area (bc plate, > 0)");
  add("--rate", o.run.problem.rate, "Imposed mean strain rate (bc rate, > 0)");
  add("--length", o.run.grid.length, "System size L (> 0)");
  add("--t-end", o.run.output.t_end, "Final time (> 0; a --resume may extend it)");
  add("--initial", o.initial, "Initial state: flow | jammed | FILE (fields.h5 or table of [y,] sigma, w)");
  add("--perturbation", o.perturbation, "Initial perturbation of sigma: random | mode | none")
      ->check(one_of({"random", "mode", "none"}));
  add("--amplitude", o.run.problem.initial.perturbation.amplitude, "Perturbation amplitude (stress units)");
  add("--mode", o.run.problem.initial.perturbation.mode, "Mode number m of --perturbation mode (>= 1)");
  add("--seed", o.run.problem.initial.perturbation.seed, "Seed of --perturbation random");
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
  group = "Output";
  add("--output-interval", o.run.output.interval, "Time between output rows");
  add("--field-every", o.field_every, "Write every k-th output row to fields.h5 (0: no field file)");
  add("--checkpoint-interval", o.checkpoint_interval, "Wall-clock seconds between checkpoints");
  sub->add_flag("--resume", o.resume, "Continue the run in --output DIR from its checkpoint, with its options (flags "
                "given must agree, except a later --t-end, which extends it)")->group(group);
  sub->add_flag("--force", o.force, "Start over in an --output DIR that already holds a run")->group(group);
  add("--progress", o.progress, "Progress bar on stderr: auto (if a terminal) | always | never")
      ->check(one_of({"auto", "always", "never"}));
  group = "";
  add("--stop-after", o.stop_after, "Testing: stop as on SIGINT after this many new output rows");
  // A repeated flag takes its last value, so a base command line can be refined by appending.
  for (auto* option : sub->get_options()) option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  registry.push_back({sub, [options, sub] { return run(*sub, *options); }});
}

}  // namespace rheochaos::cli

// rheochaos dem: discrete-element simulations of frictional disks (paper, first section and
// appendix): collide, shear, flowcurve (--rates or --sigmas), stress (walls or --feedback-time),
// export-lammps, lammps-thermo LOG. Each parses options, calls the library (recording::run_recorded,
// which writes the files) and prints; commands, files, fields: notes/dem.md.
// Exit codes: 0 ok, 2 bad input (nothing written), 1 a run failed, 130/143 stopped by
// SIGINT/SIGTERM or --stop-after, with a checkpoint (continue with --resume).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <type_traits>

#include "commands.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/recording/dem_files.hpp"
#include "rheochaos/recording/dem_recorded_run.hpp"
#include "rheochaos/reports/dem_reports.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

namespace dem = rheochaos::dem;
namespace rec = rheochaos::recording;
using nlohmann::json;

// An option with its default shown; floating-point values must be finite.
template <class T>
CLI::Option* option(CLI::App& sub, const std::string& name, T& value, const std::string& what) {
  auto* o = sub.add_option(name, value, what)->capture_default_str();
  if constexpr (std::is_floating_point_v<T>) o->check(Finite);
  return o;
}

// ---- options shared by the subcommands ---------------------------------------------------------
struct SystemOptions {
  dem::SystemSettings system;
  dem::NumericsSettings numerics;
  double k = 1.0, eta = 1.0;  // normal and tangential alike
  std::string input;          // a configuration file instead of a prepared packing
  [[nodiscard]] dem::ContactParameters contact() const {
    auto c = system.contact;
    c.k_n = c.k_t = k;
    c.eta_n = c.eta_t = eta;
    return c;
  }
};

struct RunOptions {
  CommonOptions common;
  SystemOptions system;
  dem::OutputSchedule output;
  double stop_after = 0.0;
  int field_bins = 16, map_cells = 0, blocks = 10;
  bool resume = false, force = false;
};

void add_contact_options(CLI::App& sub, SystemOptions& o, bool with_mu = true) {
  option(sub, "--k", o.k, "Spring constant k (normal and tangential)");
  option(sub, "--eta", o.eta, "Damping rate eta (dashpot eta*m_eff, normal and tangential)");
  if (with_mu) option(sub, "--mu", o.system.contact.mu, "Coulomb friction coefficient");
  sub.add_flag("--clip-attractive", o.system.contact.clip_attractive, "Clip the total normal force at 0");
}

void add_system_options(CLI::App& sub, SystemOptions& o) {
  add_contact_options(sub, o);
  auto& packing = o.system.packing;
  packing.particles = 2000;
  option(sub, "--particles", packing.particles, "Number of disks (diameters 0.7, 0.8, 0.9, 1 in equal numbers)");
  option(sub, "--phi", packing.phi, "Packing fraction (disk area / box area)");
  option(sub, "--seed", packing.seed, "Seed of the random packing");
  option(sub, "--dt", o.numerics.dt, "Time step (must resolve the contact time, t_c = 2.37 for k = eta = 1)");
  option(sub, "--skin", o.numerics.skin, "Verlet-list skin");
  option(sub, "--threads", o.numerics.threads, "OpenMP threads (0: all cores; results do not depend on it)");
  sub.add_option("--input", o.input, "Start from this configuration ('lx ly', then 'x y radius' per line)");
}

// clock: "strain" or "time"; checkpoints, fields and maps only for single runs.
void add_run_options(CLI::App& sub, RunOptions& o, const std::string& clock, bool single_run) {
  add_common_options(sub, o.common);
  add_system_options(sub, o.system);
  option(sub, "--sample-every", o.output.sample_every, "Steps between samples (time-series rows)");
  option(sub, "--blocks", o.blocks, "Blocks for the error bars");
  sub.add_flag("--resume", o.resume, "Continue the run in --output DIR from its checkpoint (bit-for-bit)");
  sub.add_flag("--force", o.force, "Start over in an --output DIR that already holds a run");
  const std::string unit = single_run ? clock : "points";
  sub.add_option("--stop-after", o.stop_after, "Testing: stop as on SIGINT after this many " + unit)->check(Finite);
  if (!single_run) return;
  option(sub, "--checkpoint-" + clock, o.output.checkpoint_every, "Write DIR/checkpoint.h5 every this much " + clock);
  option(sub, "--fields-every", o.output.fields_every, "Write y-profiles to DIR/fields.h5 every this much " + clock);
  option(sub, "--field-bins", o.field_bins, "Bins across the gap for the profiles");
  option(sub, "--map-cells", o.map_cells, "Also 2D stress maps (N x N cells) in DIR/stress_maps.h5 at the field times");
}

template <class P>
dem::Run<P> make_run(const RunOptions& o, P protocol) {
  dem::Run<P> run{o.system.system, o.system.numerics, std::move(protocol), o.output, std::nullopt};
  run.system.contact = o.system.contact();
  run.system.packing.skin = run.numerics.skin;
  if (!o.system.input.empty()) run.system.configuration = rec::read_configuration(o.system.input);
  run.protocol.blocks = o.blocks;
  return run;
}

// ---- running a protocol: recorder, progress bar, signals, summary ------------------------------
// The progress bar, the time-step warning and the --stop-after test hook.
struct CliObserver final : dem::Observer {
  CliObserver(const RunOptions& o, double end, std::uint64_t step, StopSignals& s)
      : bar(0.0, end, stderr, o.common.json ? io::ProgressBar::Mode::never : io::ProgressBar::Mode::automatic),
        bar_end(end), stop_step(step), stop_points(static_cast<std::size_t>(o.stop_after)), signals(s) {}
  void on_start(const dem::Simulation& sim, bool) override {
    const auto warning = dem::time_step_warning(sim.particles(), sim.settings());
    if (warning) std::cerr << "rheochaos: warning: " << *warning << '\n';
  }
  void on_progress(double fraction) override { bar.update(fraction * bar_end); }
  void on_sample(const dem::Simulation&, const dem::Sample& s) override {
    if (stop_step > 0 && s.step >= stop_step) signals.request();
  }
  void on_point(const dem::SteadyState&, std::size_t k) override {
    if (stop_points > 0 && k + 1 >= stop_points) signals.request();
  }
  io::ProgressBar bar;
  double bar_end;
  std::uint64_t stop_step;
  std::size_t stop_points;
  StopSignals& signals;
};

// Warnings to stderr, DIR/summary.json, the summary as JSON (--json) or text.
int report(const rec::DemSummary& summary, const json& j, const CommonOptions& common) {
  for (const auto& warning : summary.warnings) std::cerr << "rheochaos: warning: " << warning << '\n';
  if (!common.output_dir.empty()) write_json_file(std::filesystem::path(common.output_dir) / "summary.json", j);
  return print_result(common, j, summary.text);
}

// clock_per_step converts --stop-after (single runs) to steps; length scales the progress bar.
template <class P>
int run_protocol(const RunOptions& o, const dem::Run<P>& run, const std::string& command, double clock_per_step,
                 double length) {
  rec::DemOutputSettings out{o.common.output_dir, o.resume, o.field_bins, o.map_cells, {{"command", "dem " + command}}};
  out.force = o.force;
  if (!o.system.input.empty()) out.metadata.emplace_back("input", o.system.input);
  const bool scan = std::is_same_v<P, dem::RateScan> || std::is_same_v<P, dem::StressScan>;
  StopSignals signals;
  const auto stop_step = static_cast<std::uint64_t>(std::llround(o.stop_after / clock_per_step));
  CliObserver cli(o, length, scan ? 0 : stop_step, signals);
  const auto r = rec::run_recorded(run, out, {&cli}, signals.flag());
  cli.bar.finish();
  report(r.summary, reports::to_json(r.summary), o.common);
  if (r.outcome.status == dem::RunStatus::completed) return 0;
  report_stop(r.summary.stopped_at, r.checkpoint);
  return signals.exit_code();
}

// ---- subcommands (each with its own Options) ------------------------------------------------------
struct Options : RunOptions {
  dem::ShearProtocol shear;
  dem::RateScan rates;
  dem::StressScan stresses;
  std::string drive_kind = "constant";
  base::Drive drive = base::Drive::constant(0.01);
  dem::WallsProtocol walls;
  dem::FeedbackProtocol feedback;  // feedback_time > 0: Lees-Edwards rate feedback instead of walls
  rec::LammpsExportRequest lammps;
  dem::CollisionSettings collision;
  std::string log;
  double transient = 0.0;  // lammps-thermo: strain (time without a v_strain column) discarded
  Options() {
    feedback.feedback_time = 0.0;
    stresses.sigmas.clear();  // a stress scan is asked for by giving them
  }
};

int run_stress(const Options& o) {
  auto walls = o.walls;
  auto feedback = o.feedback;
  walls.sigma = feedback.sigma = o.drive;
  walls.sigma.kind = feedback.sigma.kind = base::parse_drive_kind(o.drive_kind);
  feedback.t_end = walls.t_end;
  const double dt = o.system.numerics.dt;
  if (feedback.feedback_time > 0.0) return run_protocol(o, make_run(o, feedback), "stress", dt, walls.t_end);
  return run_protocol(o, make_run(o, walls), "stress", dt, walls.t_end);
}

int run_export(const Options& o) {
  if (o.common.output_dir.empty()) throw std::invalid_argument("export-lammps needs --output DIR");
  const auto run = make_run(o, dem::ShearProtocol{});
  const auto f = rec::export_lammps_files(o.common.output_dir, run.system, run.numerics, o.lammps);
  json j{{"data", f.data.string()}, {"input", f.input.string()}, {"steps", f.steps}, {"particles", f.particles}};
  if (f.configuration) j["configuration"] = f.configuration->string();
  if (f.gap) j["gap"] = *f.gap;
  if (o.common.json) return print_json(j), 0;
  std::printf("wrote %s and %s (%llu steps); run: cd %s && lmp -in in.dem\n", f.input.c_str(), f.data.c_str(),
              static_cast<unsigned long long>(f.steps), o.common.output_dir.c_str());
  return 0;
}

int run_thermo(const Options& o) {
  const dem::ThermoTable table = rec::read_lammps_log(o.log);
  const auto summary = rec::thermo_summary(table, o.transient, o.blocks);
  if (!o.common.output_dir.empty()) {
    auto meta = io::provenance();
    meta.emplace_back("source", "LAMMPS log " + o.log);
    rec::write_thermo_files(prepare_output_dir(o.common.output_dir), table, meta);
  }
  json j = reports::to_json(summary.fields);
  j["columns"] = table.columns;
  return report(summary, j, o.common);
}

int run_collide(const Options& o) {
  auto s = o.collision;
  s.contact = o.system.contact();
  const auto r = dem::simulate_collision(s);
  const json j{{"k", o.system.k}, {"eta", o.system.eta}, {"m_eff", r.m_eff},
               {"clip_attractive", s.contact.clip_attractive}, {"restitution", r.restitution},
               {"contact_time", r.contact_time}, {"dt", r.dt},
               {"restitution_closed_form", r.closed_form ? json(r.closed_form->restitution) : json(nullptr)},
               {"contact_time_closed_form", r.closed_form ? json(r.closed_form->contact_time) : json(nullptr)}};
  if (o.common.json) return print_json(j), 0;
  std::printf("restitution e = %.6f (closed form %s), contact time t_c = %.6f (closed form %s)\n", r.restitution,
              j["restitution_closed_form"].dump().c_str(), r.contact_time,
              j["contact_time_closed_form"].dump().c_str());
  return 0;
}

}  // namespace

void register_dem(CLI::App& app, Registry& registry) {
  auto* dem_app = app.add_subcommand("dem", "Discrete-element simulations of frictional disks");
  dem_app->require_subcommand(1);
  const auto add = [&](const char* name, const char* what) { return dem_app->add_subcommand(name, what); };
  {
    auto o = std::make_shared<Options>();
    auto* sub = add("collide", "Two-disk head-on collision: restitution and contact time");
    add_common_options(*sub, o->common);
    add_contact_options(*sub, o->system, false);
    option(*sub, "--speed", o->collision.speed, "Approach speed");
    option(*sub, "--steps-per-contact", o->collision.steps_per_contact, "Time steps per contact time");
    registry.push_back({sub, [o] { return run_collide(*o); }});
  }
  {
    auto o = std::make_shared<Options>();
    auto* sub = add("shear", "Lees-Edwards simple shear at a fixed rate: stress, pressure, Z, sliding fraction");
    add_run_options(*sub, *o, "strain", true);
    option(*sub, "--rate", o->shear.rate, "Shear rate");
    option(*sub, "--strain", o->shear.strain, "Total strain (a --resume may extend it)");
    option(*sub, "--transient", o->shear.transient_strain, "Strain discarded before averaging");
    registry.push_back({sub, [o] {
      return run_protocol(*o, make_run(*o, o->shear), "shear", std::fabs(o->shear.rate) * o->system.numerics.dt,
                          o->shear.strain);
    }});
  }
  {
    auto o = std::make_shared<Options>();
    auto* sub = add("flowcurve", "Flow curve: sigma at imposed rates (--rates) or the rate at imposed --sigmas");
    add_run_options(*sub, *o, "strain", false);
    add_list_option(*sub, "--rates", o->rates.rates, "Shear rates, scanned in this order, each continuing the last");
    option(*sub, "--strain", o->rates.strain, "Strain per rate");
    option(*sub, "--transient", o->rates.transient_strain, "Strain discarded per rate");
    auto* sigmas = add_list_option(*sub, "--sigmas", o->stresses.sigmas, "Scan these stresses instead (rate feedback)");
    option(*sub, "--feedback-time", o->stresses.feedback_time, "Stress scan: d(rate)/dt = (sigma - sigma_xy)/this");
    option(*sub, "--time-per-point", o->stresses.time_per_point, "Stress scan: time per stress (second half averaged)");
    option(*sub, "--initial-rate", o->stresses.initial_rate, "Stress scan: rate at the start");
    auto* rates = sub->get_option("--rates");
    registry.push_back({sub, [o, sigmas, rates] {
      const double dt = o->system.numerics.dt;
      if (sigmas->count() > 0 && rates->count() > 0) throw std::invalid_argument("give --rates or --sigmas, not both");
      if (sigmas->count() > 0) {
        const auto n = static_cast<double>(o->stresses.sigmas.size());
        return run_protocol(*o, make_run(*o, o->stresses), "flowcurve", dt, n);
      }
      const auto n = static_cast<double>(o->rates.rates.size());
      return run_protocol(*o, make_run(*o, o->rates), "flowcurve", dt, n);
    }});
  }
  {
    auto o = std::make_shared<Options>();
    auto* sub = add("stress", "Stress control sigma(t): frozen rough bottom, top wall driven by sigma*Lx");
    add_run_options(*sub, *o, "time", true);
    auto& d = o->drive;
    option(*sub, "--sigma", d.value, "Applied shear stress (before a change; the mean of an oscillation)");
    option(*sub, "--drive", o->drive_kind, "sigma(t): constant|step|ramp|oscillation");
    option(*sub, "--sigma-final", d.final_value, "Step/ramp: stress after the change");
    option(*sub, "--t-change", d.t_change, "Step/ramp/oscillation: time of the change");
    option(*sub, "--ramp-duration", d.duration, "Ramp: duration of one leg");
    option(*sub, "--cycles", d.cycles, "Ramp: up-and-down cycles (0: one way)");
    option(*sub, "--amplitude", d.amplitude, "Oscillation: amplitude");
    option(*sub, "--angular-frequency", d.angular_frequency, "Oscillation: angular frequency");
    option(*sub, "--t-end", o->walls.t_end, "Simulated time (a --resume may extend it)");
    option(*sub, "--layer", o->walls.layer, "Boundary-layer thickness in largest diameters");
    option(*sub, "--wall-mass", o->walls.wall_mass, "Top-wall mass (0: its disks' mass)");
    option(*sub, "--feedback-time", o->feedback.feedback_time,
           "> 0: instead of walls a Lees-Edwards cell, d(rate)/dt = (sigma - sigma_xy)/this");
    option(*sub, "--initial-rate", o->feedback.initial_rate, "Feedback: rate at the start");
    registry.push_back({sub, [o] { return run_stress(*o); }});
  }
  {
    auto o = std::make_shared<Options>();
    auto* sub = add("export-lammps", "Write a LAMMPS deck and data file for the same shear (or stress) run");
    add_common_options(*sub, o->common);
    add_system_options(*sub, o->system);
    auto& r = o->lammps;
    option(*sub, "--rate", r.rate, "Shear rate");
    option(*sub, "--strain", r.strain, "Total strain");
    option(*sub, "--thermo-every", r.thermo_every, "Steps between thermo rows");
    sub->add_option("--sigma", r.sigma, "Instead: the stress-control deck (walls) at this shear stress")->check(Finite);
    option(*sub, "--t-end", r.t_end, "Stress control: simulated time");
    option(*sub, "--layer", r.layer, "Stress control: boundary-layer thickness in largest diameters");
    registry.push_back({sub, [o] { return run_export(*o); }});
  }
  {
    auto o = std::make_shared<Options>();
    auto* sub = add("lammps-thermo", "Read a LAMMPS log's thermo table (CSV, time series, mean shear stress)");
    add_common_options(*sub, o->common);
    sub->add_option("log", o->log, "LAMMPS log file")->required();
    option(*sub, "--transient", o->transient, "Strain (or time without v_strain) discarded before averaging");
    option(*sub, "--blocks", o->blocks, "Blocks for the error bar");
    registry.push_back({sub, [o] { return run_thermo(*o); }});
  }
}

}  // namespace rheochaos::cli

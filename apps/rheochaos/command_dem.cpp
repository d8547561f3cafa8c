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
#include <functional>
#include <type_traits>

#include "commands.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/options/dem_options.hpp"
#include "rheochaos/recording/dem_files.hpp"
#include "rheochaos/recording/dem_recorded_run.hpp"
#include "rheochaos/reports/dem_reports.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

namespace dem = rheochaos::dem;
namespace rec = rheochaos::recording;
using nlohmann::json;

using Request = options::DemRequest;
struct Options {
  CommonOptions common;
  Request request;
  options::OptionTable table;
};

// ---- running a protocol: recorder, progress bar, signals, summary ------------------------------
// The progress bar, the time-step warning and the --stop-after test hook.
struct CliObserver final : dem::Observer {
  CliObserver(const Options& o, double end, std::uint64_t step, StopSignals& s)
      : bar(0.0, end, stderr, o.common.json ? io::ProgressBar::Mode::never : io::ProgressBar::Mode::automatic),
        bar_end(end), stop_step(step), stop_points(static_cast<std::size_t>(o.request.stop_after)), signals(s) {}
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
int run_protocol(const Options& o, const dem::Run<P>& run, const std::string& command, double clock_per_step,
                 double length) {
  const auto out = o.request.output_settings(o.common.output_dir, command);
  const bool scan = std::is_same_v<P, dem::RateScan> || std::is_same_v<P, dem::StressScan>;
  StopSignals signals;
  const auto stop_step = static_cast<std::uint64_t>(std::llround(o.request.stop_after / clock_per_step));
  CliObserver cli(o, length, scan ? 0 : stop_step, signals);
  const auto r = rec::run_recorded(run, out, {&cli}, signals.flag());
  cli.bar.finish();
  report(r.summary, reports::to_json(r.summary), o.common);
  if (r.outcome.status == dem::RunStatus::completed) return 0;
  report_stop(r.summary.stopped_at, r.checkpoint);
  return signals.exit_code();
}

// ---- subcommands ------------------------------------------------------------------------------
int run_stress(const Options& o) {
  const auto& r = o.request;
  const double dt = r.numerics.dt;
  if (r.feedback.feedback_time > 0.0) return run_protocol(o, r.make_run(r.feedback_protocol()), "stress", dt, r.walls.t_end);
  return run_protocol(o, r.make_run(r.walls_protocol()), "stress", dt, r.walls.t_end);
}

int run_export(const Options& o) {
  if (o.common.output_dir.empty()) throw std::invalid_argument("export-lammps needs --output DIR");
  const auto run = o.request.make_run(dem::ShearProtocol{});
  const auto f = rec::export_lammps_files(o.common.output_dir, run.system, run.numerics, o.request.lammps);
  if (o.common.json) return print_json(reports::to_json(f)), 0;
  std::printf("wrote %s and %s (%llu steps); run: cd %s && lmp -in in.dem\n", f.input.c_str(), f.data.c_str(),
              static_cast<unsigned long long>(f.steps), o.common.output_dir.c_str());
  return 0;
}

int run_thermo(const Options& o) {
  const auto& r = o.request;
  const auto thermo = rec::read_lammps_thermo(r.log, r.transient, r.blocks, o.common.output_dir);
  return report(thermo.summary, reports::to_json(thermo), o.common);
}

int run_collide(const Options& o) {
  auto s = o.request.collision;
  s.contact = o.request.contact();
  const auto r = dem::simulate_collision(s);
  const json j{{"k", o.request.k}, {"eta", o.request.eta}, {"m_eff", r.m_eff},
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
  // A subcommand whose options come from the library's table; `run` gets its Options.
  const auto add = [&](const char* name, const char* what, void (*declare)(options::OptionTable&, Request&),
                       std::function<int(const Options&, CLI::App&)> run) {
    auto o = std::make_shared<Options>();
    auto* sub = dem_app->add_subcommand(name, what);
    options::add_common_options(o->table, o->common);
    declare(o->table, o->request);
    add_options(*sub, o->table);
    registry.push_back({sub, &o->table, [o, sub, run] { return run(*o, *sub); }});
  };
  add("collide", "Two-disk head-on collision: restitution and contact time", options::add_collide_options,
      [](const Options& o, CLI::App&) { return run_collide(o); });
  add("shear", "Lees-Edwards simple shear at a fixed rate: stress, pressure, Z, sliding fraction",
      options::add_shear_options, [](const Options& o, CLI::App&) {
        const auto& r = o.request;
        return run_protocol(o, r.make_run(r.shear), "shear", std::fabs(r.shear.rate) * r.numerics.dt, r.shear.strain);
      });
  add("flowcurve", "Flow curve: sigma at imposed rates (--rates) or the rate at imposed --sigmas",
      options::add_flow_curve_scan_options, [](const Options& o, CLI::App& sub) {
        const auto& r = o.request;
        const bool sigmas = sub.get_option("--sigmas")->count() > 0;
        if (sigmas && sub.get_option("--rates")->count() > 0) throw std::invalid_argument("give --rates or --sigmas, not both");
        if (sigmas) return run_protocol(o, r.make_run(r.stresses), "flowcurve", r.numerics.dt, double(r.stresses.sigmas.size()));
        return run_protocol(o, r.make_run(r.rates), "flowcurve", r.numerics.dt, double(r.rates.rates.size()));
      });
  add("stress", "Stress control sigma(t): frozen rough bottom, top wall driven by sigma*Lx", options::add_stress_options,
      [](const Options& o, CLI::App&) { return run_stress(o); });
  add("export-lammps", "Write a LAMMPS deck and data file for the same shear (or stress) run",
      options::add_export_lammps_options, [](const Options& o, CLI::App&) { return run_export(o); });
  add("lammps-thermo", "Read a LAMMPS log's thermo table (CSV, time series, mean shear stress)",
      options::add_lammps_thermo_options, [](const Options& o, CLI::App&) { return run_thermo(o); });
}

}  // namespace rheochaos::cli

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
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/recording/pde_recorded_run.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "rheochaos/reports/run_text.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

using base::format_value;

struct IntegrateOptions {
  CommonOptions common;
  RunOptions run;
  std::string progress = "auto";
  double checkpoint_interval = 60.0;  // wall-clock seconds
  int field_every = 1;  // every k-th output row goes to fields.h5; 0: no field file
  int stop_after = 0;   // test hook: behave as if SIGINT arrived after this many new output rows
  bool resume = false, force = false;
};

// Options that do not belong to the run (not stored in its checkpoint, not taken from it).
const std::vector<std::string> not_stored{"output", "resume", "force", "json", "progress", "stop-after"};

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
    bar = std::make_unique<io::ProgressBar>(info.t0, info.run.output.t_end, stderr,
                                            io::ProgressBar::parse_mode(options.progress));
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

  const pde::Run run = o.run.build();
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

  auto j = reports::to_json(run, r);
  if (!dir.empty()) {
    j["output"] = dir.string();
    write_json_file(dir / "summary.json", j);
  }
  print_result(o.common, j, reports::to_text(r, dir.string()));
  if (outcome.status == pde::RunStatus::completed) return 0;
  report_stop("at t = " + format_value(outcome.t_reached), r.record.checkpoint);
  return signals.exit_code();
}

}  // namespace

void register_integrate(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<IntegrateOptions>();
  auto& o = *options;
  auto* sub = app.add_subcommand("integrate", "Integrate the 1D sigma-w model in time (CVODE or IDA)");
  add_common_options(*sub, o.common);
  add_run_options(*sub, o.run);
  const std::string group = "Output";
  const auto add = [&](const std::string& name, auto& value, const std::string& what) {
    return sub->add_option(name, value, what)->capture_default_str()->group(group);
  };
  add("--t-end", o.run.run.output.t_end, "Final time (> 0; a --resume may extend it)")->check(Finite)->group("Run");
  add("--output-interval", o.run.run.output.interval, "Time between output rows")->check(Finite);
  add("--field-every", o.field_every, "Write every k-th output row to fields.h5 (0: no field file)");
  add("--checkpoint-interval", o.checkpoint_interval, "Wall-clock seconds between checkpoints")->check(Finite);
  sub->add_flag("--resume", o.resume, "Continue the run in --output DIR from its checkpoint, with its options (flags "
                "given must agree, except a later --t-end, which extends it)")->group(group);
  sub->add_flag("--force", o.force, "Start over in an --output DIR that already holds a run")->group(group);
  add_progress_option(*sub, o.progress, group);
  add("--stop-after", o.stop_after, "Testing: stop as on SIGINT after this many new output rows")->group("");
  take_last_values(*sub);
  registry.push_back({sub, [options, sub] { return run(*sub, *options); }});
}

}  // namespace rheochaos::cli

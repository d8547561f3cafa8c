// rheochaos integrate: implicit time integration of the 1D σ–w model — the library's run options
// fill a pde::Run, recording::run_recorded writes the files, checkpoints and resumes, with a
// progress bar and the stop signals; prints the summary.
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
#include "rheochaos/options/option_file.hpp"
#include "rheochaos/options/run_options.hpp"
#include "rheochaos/recording/pde_recorded_run.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "rheochaos/reports/run_text.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

using base::format_value;

struct IntegrateOptions {
  CommonOptions common;
  options::RunRequest run;
  options::RecordingRequest recording;
  std::string progress = "auto";
  int stop_after = 0;  // test hook: behave as if SIGINT arrived after this many new output rows
  options::OptionTable table;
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

int run(IntegrateOptions& o) {
  auto out = o.recording.output;
  out.directory = o.common.output_dir;
  o.recording.output.directory = out.directory;
  out.start = o.recording.start_mode();
  if (o.stop_after < 0) throw std::invalid_argument("--stop-after must be >= 0");
  std::optional<std::string> stored;
  if (out.start == io::StartMode::resume && (stored = stored_options(out.directory / "checkpoint.h5"))) {
    options::apply_given_options(o.table, *stored, "checkpoint options");
  }
  const pde::Run run = o.run.build();
  out.metadata = {{"command", "integrate"}};
  out.checkpoint_extras = {{"cli_options", options::given_options(o.table, not_stored)}};
  StopSignals signals;
  CliObserver cli(o, signals);
  recording::RecordedRun r;
  try {
    r = recording::run_recorded(run, out, {&cli}, signals.flag());
  } catch (const io::DifferentRunError& e) {
    if (out.start != io::StartMode::resume || stored) throw;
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
  if (!out.directory.empty()) {
    j["output"] = out.directory.string();
    write_json_file(out.directory / "summary.json", j);
  }
  print_result(o.common, j, reports::to_text(r, out.directory.string()));
  if (outcome.status == pde::RunStatus::completed) return 0;
  report_stop("at t = " + format_value(outcome.t_reached), r.record.checkpoint);
  return signals.exit_code();
}

}  // namespace

void register_integrate(CLI::App& app, Registry& registry) {
  auto o = std::make_shared<IntegrateOptions>();
  auto* sub = app.add_subcommand("integrate", "Integrate the 1D sigma-w model in time (CVODE or IDA)");
  options::add_common_options(o->table, o->common);
  options::add_run_options(o->table, o->run);
  options::add_recording_options(o->table, o->run.run.output, o->recording);
  options::add_progress_option(o->table, o->progress);
  o->table.group("");
  o->table.integer("stop-after", o->stop_after, "Testing: stop as on SIGINT after this many new output rows");
  add_options(*sub, o->table);
  registry.push_back({sub, &o->table, [o] { return run(*o); }});
}

}  // namespace rheochaos::cli

// rheochaos sweep: classify the model's runs over a grid of two of (phi, sigma, Gamma, L), rows
// into DIR/sweep.csv as they finish, resumable, on every core or MPI ranks (sweep/ in the library).
#include <memory>
#include <optional>

#include "commands.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/reports/sweep_report.hpp"
#include "rheochaos/sweep/mpi.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

struct SweepOptions {
  CommonOptions common;
  RunOptions run;
  analysis::RunClassificationSettings classification;
  std::string x, y, progress = "auto";
  sweep::Output output;
  int seeds = 1, threads = 0;
  bool merge = false;
};

int run(SweepOptions& o) {
  if (o.run.initial != "flow" && o.run.initial != "jammed") throw std::invalid_argument("--initial " + o.run.initial + ": a sweep starts from flow or jammed");
  RunOptions base = o.run;  // each point's start is chosen there: a jammed base is always valid
  if (base.bc != "rate") base.initial = "jammed";
  const sweep::Settings settings{base.build(), {sweep::parse_axis(o.x), o.y.empty() ? std::nullopt : std::optional(sweep::parse_axis(o.y)), o.seeds},
                                 o.classification, o.run.initial == "jammed" ? sweep::Start::jammed : sweep::Start::flow_where_possible};
  o.output.directory = o.common.output_dir;
  StopSignals signals;
  std::optional<io::ProgressBar> bar;
  const auto mode = io::ProgressBar::parse_mode(o.progress);
  const auto observer = [&](const sweep::Row&, std::size_t written, std::size_t total) {
    if (!bar) bar.emplace(static_cast<double>(written - 1), static_cast<double>(total), stderr, mode);
    bar->update(static_cast<double>(written));
  };
  const auto summary = o.merge ? sweep::merge_task_files(settings, o.output)
                       : sweep::launched_by_mpi() ? sweep::run_sweep_mpi(settings, o.output, observer, signals.flag())
                                                  : sweep::run_sweep(settings, o.output, o.threads, observer, signals.flag());
  if (summary.is_worker()) return summary.worker_exit_code;
  if (bar) bar->finish();
  print_result(o.common, reports::to_json(summary), reports::to_text(summary));
  return summary.stopped ? signals.exit_code() : 0;
}

}  // namespace

void register_sweep(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<SweepOptions>();
  auto& o = *options;
  auto* sub = app.add_subcommand("sweep", "Classify runs over a grid of two of phi, sigma, gamma, length (rows in DIR/sweep.csv)");
  add_common_options(*sub, o.common);
  add_run_options(*sub, o.run);
  add_lyapunov_options(*sub, o.classification.lyapunov);
  const std::string group = "Sweep";
  sub->add_option("--x", o.x, "First axis NAME:FIRST:LAST:POINTS[:lin|log], NAME phi | sigma | gamma | length")->required()->group(group);
  sub->add_option("--y", o.y, "Second axis, as --x (optional)")->group(group);
  sub->add_option("--seeds", o.seeds, "Initial conditions per point (perturbation seeds --seed, --seed + 1, ...)")->capture_default_str()->group(group);
  sub->add_flag("--resume", o.output.resume, "Continue DIR/sweep.csv: rows already there are kept, the others computed")->group(group);
  sub->add_option("--threads", o.threads, "Worker threads (0: every core; under mpirun one per rank)")->capture_default_str()->group(group);
  sub->add_option("--task-index", o.output.task_index, "Job array: this task's index, 0 ... task-count - 1")->capture_default_str()->group(group);
  sub->add_option("--task-count", o.output.task_count, "Job array: tasks; each does every task-count-th grid task")->capture_default_str()->group(group);
  sub->add_flag("--merge", o.merge, "Job array: join the --task-count complete task files into DIR/sweep.csv")->group(group);
  sub->add_option("--sample-interval", o.classification.sample_interval, "Time between samples of <gdot> (0: 2 pi/(20 onset frequency))")
      ->check(Finite)->capture_default_str()->group("Lyapunov");
  sub->add_option("--max-steps", o.classification.lyapunov.integrator.max_steps, "Steps per QR interval; a run needing more is a failed row")
      ->capture_default_str()->group("Lyapunov");
  add_progress_option(*sub, o.progress, group);
  take_last_values(*sub);
  registry.push_back({sub, [options] { return run(*options); }});
}

}  // namespace rheochaos::cli

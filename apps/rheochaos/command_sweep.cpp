// rheochaos sweep: classify the model's runs over a grid of two of (phi, sigma, Gamma, L), rows
// into DIR/sweep.csv as they finish, resumable, on every core or MPI ranks (sweep/ in the library).
#include <optional>

#include "commands.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/options/dynamics_options.hpp"
#include "rheochaos/reports/sweep_report.hpp"
#include "rheochaos/sweep/mpi.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

using SweepOptions = TableOptions<options::SweepRequest>;

int run(SweepOptions& o) {
  const auto& r = o.request;
  const auto settings = r.build();
  auto output = r.output;
  output.directory = o.common.output_dir;
  StopSignals signals;
  std::optional<io::ProgressBar> bar;
  const auto mode = io::ProgressBar::parse_mode(r.progress);
  const auto observer = [&](const sweep::Row&, std::size_t written, std::size_t total) {
    if (!bar) bar.emplace(static_cast<double>(written - 1), static_cast<double>(total), stderr, mode);
    bar->update(static_cast<double>(written));
  };
  const auto summary = r.merge ? sweep::merge_task_files(settings, output)
                       : sweep::launched_by_mpi() ? sweep::run_sweep_mpi(settings, output, observer, signals.flag())
                                                  : sweep::run_sweep(settings, output, r.threads, observer, signals.flag());
  if (summary.is_worker()) return summary.worker_exit_code;
  if (bar) bar->finish();
  print_result(o.common, reports::to_json(summary), reports::to_text(summary));
  return summary.stopped ? signals.exit_code() : 0;
}

}  // namespace

void register_sweep(CLI::App& app, Registry& registry) {
  add_table_command(app, registry, "sweep", "Classify runs over a grid of two of phi, sigma, gamma, length (rows in DIR/sweep.csv)",
                    options::add_sweep_options, run);
}

}  // namespace rheochaos::cli

// rheochaos lyapunov: the K largest Lyapunov exponents of the model (integrate's run flags) or
// of a validation system (--system lorenz | lorenz96), with error bars, the Kaplan–Yorke
// dimension and <tr J> (analysis::lyapunov_spectrum). Exit 130/143 on SIGINT/SIGTERM after
// printing the estimates so far.

#include "commands.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/options/dynamics_options.hpp"
#include "rheochaos/reports/lyapunov_report.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "rheochaos/reports/run_text.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

using LyapunovOptions = TableOptions<options::LyapunovRequest>;

int run(LyapunovOptions& o) {
  auto s = o.request.settings;
  // Progress over the longest possible run; the tolerance usually ends it earlier.
  io::ProgressBar bar(0.0, s.transient + s.max_time, stderr, io::ProgressBar::parse_mode(o.request.progress));
  const auto observer = [&bar](const analysis::LyapunovProgress& p) { bar.update(p.t); };
  analysis::LyapunovResult r;
  nlohmann::json out;
  StopSignals signals;
  if (const auto example = o.request.test_system(s)) {
    r = analysis::lyapunov_spectrum(example->system, 0.0, example->initial_state, s, observer, signals.flag());
    out = reports::to_json(r);
  } else {
    const auto run = o.request.run.build();
    r = analysis::lyapunov_spectrum(run, s, observer, signals.flag());
    out = reports::to_json(r);
    out.update(reports::run_parameters(run));
  }
  bar.finish();
  if (!o.common.output_dir.empty()) write_json_file(prepare_output_dir(o.common.output_dir) / "lyapunov.json", out);
  print_result(o.common, out, reports::to_text(r));
  return r.stopped ? signals.exit_code() : 0;
}

}  // namespace

void register_lyapunov(CLI::App& app, Registry& registry) {
  add_table_command(app, registry, "lyapunov", "Lyapunov exponents (tangent-linear equations, QR) of the model or a test system",
                    options::add_lyapunov_command_options, run);
}

}  // namespace rheochaos::cli

// rheochaos classify: is a model run stationary, jammed, periodic (with which period),
// quasi-periodic or chaotic? One integration of the state and its tangent vector gives λ₁ and
// the sampled ⟨γ̇⟩(t) (analysis::classify_run; the rules are in the README).
#include "commands.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/options/dynamics_options.hpp"
#include "rheochaos/reports/classification_report.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "rheochaos/reports/run_text.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

int run_classify(const TableOptions<options::ClassifyRequest>& o) {
  const auto run = o.request.run.build();
  const auto& s = o.request.settings;
  io::ProgressBar bar(0.0, s.lyapunov.transient + s.lyapunov.max_time, stderr,
                      io::ProgressBar::parse_mode(o.request.progress));
  StopSignals signals;
  const auto observer = [&bar](const analysis::LyapunovProgress& p) { bar.update(p.t); };
  const auto r = analysis::classify_run(run, s, observer, signals.flag());
  bar.finish();
  auto out = reports::to_json(r);
  out.update(reports::run_parameters(run));
  if (!o.common.output_dir.empty()) write_json_file(prepare_output_dir(o.common.output_dir) / "classification.json", out);
  print_result(o.common, out, reports::to_text(r));
  return r.lyapunov.stopped ? signals.exit_code() : 0;
}

}  // namespace

void register_classify(CLI::App& app, Registry& registry) {
  add_table_command(app, registry, "classify", "Classify a model run: stationary, jammed, periodic, quasi-periodic or chaotic",
                    options::add_classify_options, run_classify);
}

}  // namespace rheochaos::cli

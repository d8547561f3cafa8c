// rheochaos classify: is a model run stationary, jammed, periodic (with which period),
// quasi-periodic or chaotic? One integration of the state and its tangent vector gives λ₁ and
// the sampled ⟨γ̇⟩(t) (analysis::classify_run; the rules are in the README).
#include <memory>

#include "commands.hpp"
#include "rheochaos/analysis/run_classification.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/reports/classification_report.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "rheochaos/reports/run_text.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

struct ClassifyOptions {
  CommonOptions common;
  RunOptions run;
  analysis::RunClassificationSettings settings;
  std::string progress = "auto";
};

int run(const ClassifyOptions& o) {
  const auto settings = o.run.build();
  const auto& s = o.settings.lyapunov;
  io::ProgressBar bar(0.0, s.transient + s.max_time, stderr, io::ProgressBar::parse_mode(o.progress));
  StopSignals signals;
  const auto r = analysis::classify_run(settings, o.settings, [&bar](const analysis::LyapunovProgress& p) { bar.update(p.t); },
                                        signals.flag());
  bar.finish();
  auto out = reports::to_json(r);
  out.update(reports::run_parameters(settings));
  if (!o.common.output_dir.empty()) write_json_file(prepare_output_dir(o.common.output_dir) / "classification.json", out);
  print_result(o.common, out, reports::to_text(r));
  return r.lyapunov.stopped ? signals.exit_code() : 0;
}

}  // namespace

void register_classify(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<ClassifyOptions>();
  auto& o = *options;
  auto* sub = app.add_subcommand("classify", "Classify a model run: stationary, jammed, periodic, quasi-periodic or chaotic");
  add_common_options(*sub, o.common);
  add_run_options(*sub, o.run);
  add_lyapunov_options(*sub, o.settings.lyapunov);
  sub->add_option("--sample-interval", o.settings.sample_interval, "Time between samples of <gdot> (0: 2 pi/(20 onset frequency))")
      ->check(Finite)->capture_default_str()->group("Lyapunov");
  add_progress_option(*sub, o.progress, "Lyapunov");
  take_last_values(*sub);
  registry.push_back({sub, [options] { return run(*options); }});
}

}  // namespace rheochaos::cli

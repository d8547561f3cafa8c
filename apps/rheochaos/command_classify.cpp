// rheochaos classify: is a model run stationary, jammed, periodic (with which period),
// quasi-periodic or chaotic? One integration of the state and its tangent vector gives λ₁ and
// the sampled ⟨γ̇⟩(t) (analysis::classify_run; the rules are in the README).
#include <cstdio>
#include <fstream>
#include <memory>

#include "commands.hpp"
#include "rheochaos/analysis/run_classification.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/reports/classification_report.hpp"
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
  const auto mode = o.progress == "always" ? io::ProgressBar::Mode::always
                    : o.progress == "never" ? io::ProgressBar::Mode::never
                                            : io::ProgressBar::Mode::automatic;
  io::ProgressBar bar(0.0, s.transient + s.max_time, stderr, mode);
  StopSignals signals;
  const auto r = analysis::classify_run(settings, o.settings, [&bar](const analysis::LyapunovProgress& p) { bar.update(p.t); },
                                        signals.flag());
  bar.finish();
  auto out = reports::to_json(r);
  out["phi"] = settings.problem.phi;
  out["sigma"] = settings.problem.drive.value;
  out["gamma"] = settings.problem.model.Gamma;
  out["length"] = settings.grid.length;
  out["points"] = settings.grid.points;
  if (!o.common.output_dir.empty()) std::ofstream(prepare_output_dir(o.common.output_dir) / "classification.json") << out.dump(2) << '\n';
  if (o.common.json) {
    print_json(out);
  } else {
    const auto& c = r.classification;
    std::printf("%s", std::string(analysis::to_string(c.kind)).c_str());
    if (c.period) std::printf(" with period %s (%d maxima)", base::format_value(*c.period).c_str(), c.multiplicity);
    std::printf("; lambda_1 = %s +- %s, 0-1 K = %s, <gdot> = %s +- %s over t = %s\n",
                base::format_value(r.lyapunov.lambda[0]).c_str(), base::format_value(r.lyapunov.lambda_err[0]).c_str(),
                c.zero_one_K ? base::format_value(*c.zero_one_K).c_str() : "--", base::format_value(r.mean_gdot).c_str(),
                base::format_value(r.std_gdot).c_str(), base::format_value(r.lyapunov.t_average).c_str());
    for (const auto& note : c.notes) std::printf("note: %s\n", note.c_str());
  }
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
  sub->add_option("--progress", o.progress, "Progress bar on stderr: auto (if a terminal) | always | never")
      ->check(CLI::IsMember({"auto", "always", "never"}))->capture_default_str()->group("Lyapunov");
  for (auto* option : sub->get_options()) option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  registry.push_back({sub, [options] { return run(*options); }});
}

}  // namespace rheochaos::cli

// rheochaos lyapunov: the K largest Lyapunov exponents of the model (integrate's run flags) or
// of a validation system (--system lorenz | lorenz96), with error bars, the Kaplan–Yorke
// dimension and <tr J> (analysis::lyapunov_spectrum). Exit 130/143 on SIGINT/SIGTERM after
// printing the estimates so far.
#include <cstdio>
#include <fstream>
#include <memory>

#include "commands.hpp"
#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/test_systems.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/reports/lyapunov_report.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace rheochaos::cli {
namespace {

struct LyapunovOptions {
  CommonOptions common;
  RunOptions run;
  analysis::LyapunovSettings settings;
  std::string system = "model";
  int size = 40;
  double forcing = 8.0;
  std::string progress = "auto";
};

int run(LyapunovOptions& o) {
  auto& s = o.settings;
  const auto mode = o.progress == "always" ? io::ProgressBar::Mode::always
                    : o.progress == "never" ? io::ProgressBar::Mode::never
                                            : io::ProgressBar::Mode::automatic;
  // Progress over the longest possible run; the tolerance usually ends it earlier.
  io::ProgressBar bar(0.0, s.transient + s.max_time, stderr, mode);
  const auto observer = [&bar](const analysis::LyapunovProgress& p) { bar.update(p.t); };
  analysis::LyapunovResult r;
  nlohmann::json out;
  StopSignals signals;
  if (o.system == "model") {
    const auto settings = o.run.build();
    r = analysis::lyapunov_spectrum(settings, s, observer, signals.flag());
    out = reports::to_json(r);
    out["phi"] = settings.problem.phi;
    out["sigma"] = settings.problem.drive.value;
    out["gamma"] = settings.problem.model.Gamma;
    out["length"] = settings.grid.length;
    out["points"] = settings.grid.points;
  } else {
    const auto example = o.system == "lorenz" ? analysis::lorenz() : analysis::lorenz96(o.size, o.forcing);
    s.integrator.rtol = o.run.rtol;
    s.integrator.atol = o.run.atol;
    s.integrator.max_step = o.run.max_step;
    r = analysis::lyapunov_spectrum(example.system, 0.0, example.initial_state, s, observer, signals.flag());
    out = reports::to_json(r);
  }
  bar.finish();
  if (!o.common.output_dir.empty()) std::ofstream(prepare_output_dir(o.common.output_dir) / "lyapunov.json") << out.dump(2) << '\n';
  if (o.common.json) {
    print_json(out);
  } else {
    for (std::size_t i = 0; i < r.lambda.size(); ++i) {
      std::printf("lambda_%zu = %s +- %s\n", i + 1, base::format_value(r.lambda[i]).c_str(),
                  base::format_value(r.lambda_err[i]).c_str());
    }
    std::printf("averaged over t = %s after a transient of %s (QR every %s)%s; <tr J> = %s; Kaplan-Yorke %s\n",
                base::format_value(r.t_average).c_str(), base::format_value(r.t_transient).c_str(),
                base::format_value(r.qr_interval).c_str(), r.converged ? ", tolerance met" : ", tolerance NOT met",
                base::format_value(r.trace_average).c_str(),
                r.kaplan_yorke ? base::format_value(*r.kaplan_yorke).c_str() : r.kaplan_yorke_why->c_str());
  }
  return r.stopped ? signals.exit_code() : 0;
}

}  // namespace

void register_lyapunov(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<LyapunovOptions>();
  auto& o = *options;
  auto& s = o.settings;
  auto* sub = app.add_subcommand("lyapunov", "Lyapunov exponents (tangent-linear equations, QR) of the model or a test system");
  add_common_options(*sub, o.common);
  add_run_options(*sub, o.run);
  const std::string group = "Lyapunov";
  sub->add_option("--system", o.system, "model | lorenz (sigma 10, rho 28, beta 8/3) | lorenz96")
      ->check(CLI::IsMember({"model", "lorenz", "lorenz96"}))->capture_default_str()->group(group);
  sub->add_option("--size", o.size, "lorenz96: number of variables N (>= 4)")->capture_default_str()->group(group);
  sub->add_option("--forcing", o.forcing, "lorenz96: forcing F")->check(Finite)->capture_default_str()->group(group);
  sub->add_option("--exponents", s.exponents, "Number K of exponents, largest first (1 <= K <= system size)")
      ->capture_default_str()->group(group);
  add_lyapunov_options(*sub, s);
  sub->add_option("--progress", o.progress, "Progress bar on stderr: auto (if a terminal) | always | never")
      ->check(CLI::IsMember({"auto", "always", "never"}))->capture_default_str()->group(group);
  for (auto* option : sub->get_options()) option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  registry.push_back({sub, [options] { return run(*options); }});
}

}  // namespace rheochaos::cli

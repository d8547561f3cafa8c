// rheochaos lyapunov: the K largest Lyapunov exponents of the model (integrate's run flags) or
// of a validation system (--system lorenz | lorenz96), with error bars, the Kaplan–Yorke
// dimension and <tr J> (analysis::lyapunov_spectrum). Exit 130/143 on SIGINT/SIGTERM after
// printing the estimates so far.
#include <memory>

#include "commands.hpp"
#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/test_systems.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/reports/lyapunov_report.hpp"
#include "rheochaos/reports/run_reports.hpp"
#include "rheochaos/reports/run_text.hpp"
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
  // Progress over the longest possible run; the tolerance usually ends it earlier.
  io::ProgressBar bar(0.0, s.transient + s.max_time, stderr, io::ProgressBar::parse_mode(o.progress));
  const auto observer = [&bar](const analysis::LyapunovProgress& p) { bar.update(p.t); };
  analysis::LyapunovResult r;
  nlohmann::json out;
  StopSignals signals;
  if (o.system == "model") {
    const auto settings = o.run.build();
    r = analysis::lyapunov_spectrum(settings, s, observer, signals.flag());
    out = reports::to_json(r);
    out.update(reports::run_parameters(settings));
  } else {
    const auto example = o.system == "lorenz" ? analysis::lorenz() : analysis::lorenz96(o.size, o.forcing);
    s.integrator.rtol = o.run.run.solver.rtol;
    s.integrator.atol = o.run.run.solver.atol;
    s.integrator.max_step = o.run.run.solver.max_step;
    r = analysis::lyapunov_spectrum(example.system, 0.0, example.initial_state, s, observer, signals.flag());
    out = reports::to_json(r);
  }
  bar.finish();
  if (!o.common.output_dir.empty()) write_json_file(prepare_output_dir(o.common.output_dir) / "lyapunov.json", out);
  print_result(o.common, out, reports::to_text(r));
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
  add_progress_option(*sub, o.progress, group);
  take_last_values(*sub);
  registry.push_back({sub, [options] { return run(*options); }});
}

}  // namespace rheochaos::cli

// rheochaos flowcurve: γ̇(σ) at one packing fraction, with the windows where stationary flow
// is unstable (dγ̇/dσ < 0) and where the jammed state is stable (γ̇ < 0).
#include "commands.hpp"
#include "model_options.hpp"
#include "rheochaos/base/sampling.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/recording/stability_files.hpp"
#include "rheochaos/reports/stability_reports.hpp"
#include "rheochaos/reports/stability_text.hpp"

namespace rheochaos::cli {
namespace {

struct FlowCurveOptions {
  CommonOptions common;
  ModelOptions model;
  double phi = stability::path1_phi;
  double sigma_min = 1e-3;
  double sigma_max = 2.0;
  int points = 200;
  std::string spacing = "log";
};

int run(const FlowCurveOptions& o) {
  const auto params = o.model.build();
  if (o.sigma_min <= 0) throw std::invalid_argument("sigma min = " + base::format_value(o.sigma_min) + " must be > 0");
  const auto sigmas = base::sample_range("sigma", o.sigma_min, o.sigma_max, o.points, o.spacing == "log");
  const auto table = stability::tabulate_flow_curve(params, o.phi, sigmas);
  if (!o.common.output_dir.empty()) recording::write_flow_curve_table(o.common.output_dir, table, params);
  return print_result(o.common, reports::to_json(table), reports::to_text(table));
}

}  // namespace

void register_flowcurve(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<FlowCurveOptions>();
  auto* sub = app.add_subcommand("flowcurve", "Flow curve gdot(sigma) at one packing fraction");
  add_common_options(*sub, options->common);
  add_model_options(*sub, options->model, /*with_gamma=*/false);
  sub->add_option("--phi", options->phi, "Packing fraction")->check(Finite)->capture_default_str();
  sub->add_option("--sigma-min", options->sigma_min, "Smallest stress")->check(Finite)->capture_default_str();
  sub->add_option("--sigma-max", options->sigma_max, "Largest stress")->check(Finite)->capture_default_str();
  sub->add_option("--points", options->points, "Number of stresses")->capture_default_str();
  sub->add_option("--spacing", options->spacing, "log | linear")
      ->check(CLI::IsMember({"log", "linear"}))->capture_default_str();
  registry.push_back({sub, [options] { return run(*options); }});
}

}  // namespace rheochaos::cli

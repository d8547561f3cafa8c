// rheochaos phase-diagram: the model's (φ, σ) phase diagram from linear stability — regime
// boundaries σ_i(φ), the critical and yield points, the paper's two reference paths, and the
// time-dependent window of finite systems — as CSV, JSON and a PNG figure.
#include <fstream>

#include "commands.hpp"
#include "model_options.hpp"
#include "rheochaos/recording/stability_files.hpp"
#include "rheochaos/reports/stability_reports.hpp"
#include "rheochaos/reports/stability_text.hpp"

namespace rheochaos::cli {
namespace {

struct PhaseDiagramOptions {
  CommonOptions common;
  ModelOptions model;
  stability::PhaseDiagramQuery query;
  std::string bc = "walls";
  bool plot = true;
};

int run(PhaseDiagramOptions o) {
  const auto params = o.model.build();
  o.query.bc = model::parse_boundary_condition(o.bc);
  const auto diagram = stability::compute_phase_diagram(params, o.query);
  auto j = reports::to_json(diagram, params, /*with_boundaries=*/o.common.json);
  std::string text = reports::to_text(diagram);
  if (!o.common.output_dir.empty()) {
    const std::filesystem::path dir = o.common.output_dir;
    recording::write_phase_diagram(dir, diagram, params);
    std::ofstream(dir / "summary.json") << reports::to_json(diagram, params, false).dump(2) << '\n';
    if (o.plot && render_figure("phase_diagram.py", dir)) j["figure"] = (dir / "phase_diagram.png").string();
    text += "results written to " + dir.string() + "\n";
  }
  return print_result(o.common, j, text);
}

}  // namespace

void register_phase_diagram(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<PhaseDiagramOptions>();
  auto* sub = app.add_subcommand("phase-diagram", "Phase diagram in (phi, sigma) from linear stability");
  add_common_options(*sub, options->common);
  add_model_options(*sub, options->model);
  sub->add_option("--phi-min", options->query.phi_min, "Smallest packing fraction")->check(Finite)->capture_default_str();
  sub->add_option("--phi-max", options->query.phi_max, "Largest packing fraction")->check(Finite)->capture_default_str();
  sub->add_option("--phi-points", options->query.phi_points, "Packing fractions on the grid")->capture_default_str();
  sub->add_option("--sigma-min", options->query.sigma_min, "Smallest stress of the path flow curves")
      ->check(Finite)->capture_default_str();
  sub->add_option("--sigma-max", options->query.sigma_max, "Largest stress")->check(Finite)->capture_default_str();
  sub->add_option("--path-points", options->query.path_points, "Stresses along each reference path")->capture_default_str();
  add_list_option(*sub, "--length", options->query.lengths, "Finite system sizes L; without values: none", true);
  sub->add_option("--bc", options->bc, "Boundary condition for finite L: walls | top | plate | rate")
      ->check(CLI::IsMember({"walls", "top", "plate", "rate"}))->capture_default_str();
  sub->add_option("--plate-mass", options->query.plate_mass, "Top plate mass per unit area (bc plate)")
      ->check(Finite)->capture_default_str();
  sub->add_flag("!--no-plot", options->plot, "Do not render the PNG figure");
  registry.push_back({sub, [options] { return run(*options); }});
}

}  // namespace rheochaos::cli

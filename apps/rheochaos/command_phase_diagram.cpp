// rheochaos phase-diagram: the model's (φ, σ) phase diagram from linear stability — regime
// boundaries σ_i(φ), the critical and yield points, the paper's two reference paths, and the
// time-dependent window of finite systems — as CSV, JSON and a PNG figure.
#include "commands.hpp"
#include "rheochaos/options/analysis_options.hpp"
#include "rheochaos/recording/stability_files.hpp"
#include "rheochaos/reports/stability_reports.hpp"
#include "rheochaos/reports/stability_text.hpp"

namespace rheochaos::cli {
namespace {

int run_phase_diagram(const TableOptions<options::PhaseDiagramRequest>& o) {
  const auto params = o.request.model.build();
  const auto diagram = stability::compute_phase_diagram(params, o.request.build());
  auto j = reports::to_json(diagram, params, /*with_boundaries=*/o.common.json);
  std::string text = reports::to_text(diagram);
  if (!o.common.output_dir.empty()) {
    const std::filesystem::path dir = o.common.output_dir;
    recording::write_phase_diagram(dir, diagram, params);
    write_json_file(dir / "summary.json", reports::to_json(diagram, params, false));
    if (o.request.plot && render_figure("phase_diagram.py", dir)) j["figure"] = (dir / "phase_diagram.png").string();
    text += "results written to " + dir.string() + "\n";
  }
  return print_result(o.common, j, text);
}

}  // namespace

void register_phase_diagram(CLI::App& app, Registry& registry) {
  add_table_command(app, registry, "phase-diagram", "Phase diagram in (phi, sigma) from linear stability",
                    options::add_phase_diagram_options, run_phase_diagram);
}

}  // namespace rheochaos::cli

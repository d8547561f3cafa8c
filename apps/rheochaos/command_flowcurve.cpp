// rheochaos flowcurve: γ̇(σ) at one packing fraction, with the windows where stationary flow
// is unstable (dγ̇/dσ < 0) and where the jammed state is stable (γ̇ < 0).
#include "commands.hpp"
#include "rheochaos/options/analysis_options.hpp"
#include "rheochaos/recording/stability_files.hpp"
#include "rheochaos/reports/stability_reports.hpp"
#include "rheochaos/reports/stability_text.hpp"

namespace rheochaos::cli {
namespace {

int run_flowcurve(const TableOptions<options::FlowCurveRequest>& o) {
  const auto params = o.request.model.build();
  const auto table = stability::tabulate_flow_curve(params, o.request.phi, o.request.sigmas());
  if (!o.common.output_dir.empty()) recording::write_flow_curve_table(o.common.output_dir, table, params);
  return print_result(o.common, reports::to_json(table), reports::to_text(table));
}

}  // namespace

void register_flowcurve(CLI::App& app, Registry& registry) {
  add_table_command(app, registry, "flowcurve", "Flow curve gdot(sigma) at one packing fraction",
                    options::add_flow_curve_options, run_flowcurve);
}

}  // namespace rheochaos::cli

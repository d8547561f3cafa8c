// rheochaos flowcurve: γ̇(σ) at one packing fraction, with the windows where stationary flow
// is unstable (dγ̇/dσ < 0) and where the jammed state is stable (γ̇ < 0).
#include "commands.hpp"
#include "rheochaos/options/analysis_options.hpp"
#include "rheochaos/recording/stability_files.hpp"
#include "rheochaos/reports/stability_reports.hpp"
#include "rheochaos/reports/stability_text.hpp"

namespace rheochaos::cli {

void register_flowcurve(CLI::App& app, Registry& registry) {
  struct Options {
    CommonOptions common;
    options::FlowCurveRequest request;
    options::OptionTable table;
  };
  auto o = std::make_shared<Options>();
  auto* sub = app.add_subcommand("flowcurve", "Flow curve gdot(sigma) at one packing fraction");
  options::add_common_options(o->table, o->common);
  options::add_flow_curve_options(o->table, o->request);
  add_options(*sub, o->table);
  registry.push_back({sub, &o->table, [o] {
    const auto params = o->request.model.build();
    const auto table = stability::tabulate_flow_curve(params, o->request.phi, o->request.sigmas());
    if (!o->common.output_dir.empty()) recording::write_flow_curve_table(o->common.output_dir, table, params);
    return print_result(o->common, reports::to_json(table), reports::to_text(table));
  }});
}

}  // namespace rheochaos::cli

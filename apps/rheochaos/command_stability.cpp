// rheochaos stability: growth rates Ω(k) of stationary flow or of the jammed state at (φ, σ),
// the unstable band k < k_c, the frequency at onset and the critical system size.
#include "commands.hpp"
#include "rheochaos/options/analysis_options.hpp"
#include "rheochaos/recording/stability_files.hpp"
#include "rheochaos/reports/stability_reports.hpp"
#include "rheochaos/reports/stability_text.hpp"

namespace rheochaos::cli {
namespace {

int run_stability(const TableOptions<options::StabilityRequest>& o) {
  const auto params = o.request.model.build();
  const auto a = stability::analyse_point(params, o.request.build());
  if (!o.common.output_dir.empty() && !a.dispersion.empty()) recording::write_dispersion(o.common.output_dir, a, params);
  return print_result(o.common, reports::to_json(a), reports::to_text(a));
}

}  // namespace

void register_stability(CLI::App& app, Registry& registry) {
  add_table_command(app, registry, "stability", "Linear stability of stationary flow or the jammed state",
                    options::add_stability_options, run_stability);
}

}  // namespace rheochaos::cli

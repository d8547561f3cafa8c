// rheochaos stability: growth rates Ω(k) of stationary flow or of the jammed state at (φ, σ),
// the unstable band k < k_c, the frequency at onset and the critical system size.
#include "commands.hpp"
#include "model_options.hpp"
#include "rheochaos/recording/stability_files.hpp"
#include "rheochaos/reports/stability_reports.hpp"
#include "rheochaos/reports/stability_text.hpp"

namespace rheochaos::cli {
namespace {

struct StabilityOptions {
  CommonOptions common;
  ModelOptions model;
  stability::PointQuery query;
  std::string state = "auto";
  std::string bc = "walls";
  double length = 0.0;
  bool length_given = false;  // otherwise an infinite system
};

int run(StabilityOptions o) {
  const auto params = o.model.build();
  o.query.state = stability::parse_state_choice(o.state);
  o.query.bc = model::parse_boundary_condition(o.bc);
  if (o.length_given) o.query.length = o.length;
  const auto a = stability::analyse_point(params, o.query);
  if (!o.common.output_dir.empty() && !a.dispersion.empty()) recording::write_dispersion(o.common.output_dir, a, params);
  return print_result(o.common, reports::to_json(a), reports::to_text(a));
}

}  // namespace

void register_stability(CLI::App& app, Registry& registry) {
  auto options = std::make_shared<StabilityOptions>();
  auto* sub = app.add_subcommand("stability", "Linear stability of stationary flow or the jammed state");
  add_common_options(*sub, options->common);
  add_model_options(*sub, options->model);
  sub->add_option("--phi", options->query.phi, "Packing fraction")->check(Finite)->capture_default_str();
  sub->add_option("--sigma", options->query.sigma, "Imposed stress (> 0)")->check(Finite)->capture_default_str();
  sub->add_option("--k", options->query.k, "Wavenumber (>= 0)")->check(Finite)->capture_default_str();
  sub->add_option("--state", options->state, "auto (flow if it exists) | flow | jammed")
      ->check(CLI::IsMember({"auto", "flow", "jammed"}))->capture_default_str();
  sub->add_option("--bc", options->bc, "Boundary condition: walls | top | plate | rate")
      ->check(CLI::IsMember({"walls", "top", "plate", "rate"}))->capture_default_str();
  auto* length = sub->add_option("--length", options->length,
                                 "System size L (> 0) for the lowest allowed wavenumber")
                     ->check(Finite);
  sub->add_option("--plate-mass", options->query.plate_mass, "Top plate mass per unit area (bc plate)")
      ->check(Finite)->capture_default_str();
  sub->add_option("--k-points", options->query.k_points, "Also tabulate Omega(k) at this many k from 0");
  sub->add_option("--k-max", options->query.k_max, "Largest k of the table (default 2 k_c)")->check(Finite);
  registry.push_back({sub, [options, length] {
                        options->length_given = length->count() > 0;
                        return run(*options);
                      }});
}

}  // namespace rheochaos::cli

// rheochaos fit flowcurve FILE…: a(φ) per file (or per packing of LAMMPS logs) with b, c shared,
// the a(φ) power law for three or more packings, the model's units; fit.json, residuals.csv and
// model.toml with --output. rheochaos fit gamma FILE: Γ from a time series (or LAMMPS log) of the
// response to a stress step, or from the statistics of a stress-controlled run (--from statistics).
#include <iostream>

#include "commands.hpp"
#include "rheochaos/fit/fit_report.hpp"
#include "rheochaos/fit/flow_curve_study.hpp"
#include "rheochaos/options/fit_options.hpp"
#include "rheochaos/recording/fit_files.hpp"
#include "rheochaos/recording/flow_curve_fit_directory.hpp"
#include "rheochaos/reports/fit_reports.hpp"
#include "rheochaos/reports/run_text.hpp"

namespace rheochaos::cli {
namespace {

using FitFlowCurveOptions = TableOptions<options::FlowCurveFitRequest>;

using FitGammaOptions = TableOptions<options::GammaFitRequest>;

template <class Result>
int report_gamma(const FitGammaOptions& o, const Result& result, const nlohmann::json& j) {
  if (!o.common.output_dir.empty()) write_json_file(prepare_output_dir(o.common.output_dir) / "fit.json", j);
  for (const auto& w : result.warnings) std::cerr << "rheochaos: warning: " << w << '\n';
  print_result(o.common, j, reports::to_text(result));
  if (result.converged) return 0;
  std::cerr << "rheochaos: error: the Gamma fit did not converge: " << result.why << " (best point printed above)\n";
  return exit_failure;
}

int run_gamma(const FitGammaOptions& o) {
  const auto& r = o.request;
  if (r.from_statistics()) {
    const auto experiment = r.statistics_experiment();
    const auto data = recording::read_rate_series(r.file, r.t_step, r.data_format());
    const auto result = fit::fit_gamma_statistics(data, experiment, r.statistics_settings());
    return report_gamma(o, result, reports::to_json(result, data));
  }
  const auto experiment = r.experiment();
  const auto data = recording::read_step_response(r.file, r.t_step, r.data_format());
  const auto result = fit::fit_gamma_step(data, experiment, r.step_settings());
  return report_gamma(o, result, reports::to_json(result, data));
}

int run(const FitFlowCurveOptions& o) {
  const auto& r = o.request;
  std::vector<recording::FlowCurveInput> inputs;
  for (std::size_t k = 0; k < r.files.size(); ++k) {
    inputs.push_back(recording::read_flow_curve_input(r.files[k], r.reading(k)));
    const auto dropped = inputs.back().dropped;
    if (dropped > 0) std::cerr << "rheochaos: warning: " << r.files[k] << ": dropped " << dropped << " point(s) whose error is nan\n";
  }
  const auto data = recording::assemble_flow_curves(std::move(inputs));
  const fit::FlowCurveStudy s = fit::study_flow_curves(data, r.study());
  const auto j = reports::to_json(s.flow, s.law_or_null(), s.units);
  if (!o.common.output_dir.empty()) recording::write_flow_curve_fit_directory(o.common.output_dir, j.dump(2), data, s);
  print_result(o.common, j, fit::report_text(s.flow, s.law_or_null(), s.units));
  if (!s.flow.valid_model()) {
    std::cerr << "rheochaos: error: " << (s.flow.converged ? "c ran to its bound 0: no valid model" : "the fit did not converge: " + s.flow.why)
              << " (best point printed above)\n";
    return exit_failure;
  }
  return 0;
}

}  // namespace

void register_fit(CLI::App& app, Registry& registry) {
  auto* fit = app.add_subcommand("fit", "Fit the model to data: flow-curve coefficients a(phi), b, c");
  fit->require_subcommand(1);
  add_table_command(*fit, registry, "flowcurve", "Fit a per file (one per phi), b and c shared, to flow-curve CSVs or LAMMPS logs",
                    options::add_flow_curve_fit_options, run);
  add_table_command(*fit, registry, "gamma",
                    "Fit Gamma to a stress step's response or a stress-controlled run's statistics (time_series.csv, LAMMPS log)",
                    options::add_gamma_fit_options, run_gamma);
}

}  // namespace rheochaos::cli

// rheochaos fit flowcurve FILE…: a(φ) per file with b, c shared, the a(φ) power law for three or
// more packings, the model's units; fit.json, residuals.csv and model.toml with --output.
// rheochaos fit gamma FILE: Γ from a time series of the response to a stress step.
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "rheochaos/fit/fit_report.hpp"
#include "rheochaos/fit/flow_curve_study.hpp"
#include "rheochaos/recording/fit_files.hpp"
#include "rheochaos/reports/fit_reports.hpp"
#include "rheochaos/reports/run_text.hpp"
#include "model_options.hpp"

namespace rheochaos::cli {
namespace {

struct FitFlowCurveOptions {
  CommonOptions common;
  std::vector<std::string> files;
  std::vector<double> phi;
  bool ignore_errors = false;
  bool drop_unestimated = false;
  std::optional<double> jammed_below;
  fit::FlowCurveStudySettings study;
};

struct FitGammaOptions {
  CommonOptions common;
  ModelOptions model;
  std::string file;
  double phi = 0.7975, sigma_before = 0.0, sigma = 0.0, t_step = 0.0, length = 10.0, plate_mass = 1.0;
  int points = 65;
  std::string bc = "walls";
  fit::GammaFitSettings settings;
};

int run_gamma(const FitGammaOptions& o) {
  fit::StepExperiment e;
  e.run.problem.phi = o.phi;
  e.run.problem.model = o.model.build();
  e.run.problem.bc = model::parse_boundary_condition(o.bc);
  e.run.problem.drive = rheochaos::base::Drive::constant(o.sigma);
  e.run.grid.length = o.length;
  e.run.grid.points = o.points;
  e.run.problem.plate_mass = o.plate_mass;
  e.sigma_before = o.sigma_before;
  const auto data = recording::read_step_response(o.file, o.t_step);
  const fit::GammaFit result = fit::fit_gamma_step(data, e, o.settings);
  const auto j = reports::to_json(result, data);
  if (!o.common.output_dir.empty()) write_json_file(prepare_output_dir(o.common.output_dir) / "fit.json", j);
  for (const auto& w : result.warnings) std::cerr << "rheochaos: warning: " << w << '\n';
  print_result(o.common, j, reports::to_text(result));
  if (result.converged) return 0;
  std::cerr << "rheochaos: error: the Gamma fit did not converge: " << result.why << " (best point printed above)\n";
  return exit_failure;
}

int run(const FitFlowCurveOptions& o) {
  if (!o.phi.empty() && o.phi.size() != o.files.size()) {
    throw std::invalid_argument("--phi given " + std::to_string(o.phi.size()) + " times for " +
                                std::to_string(o.files.size()) + " files (give it once per file, in order)");
  }
  std::vector<fit::FlowCurveData> data;
  for (std::size_t k = 0; k < o.files.size(); ++k) {
    std::size_t dropped = 0;
    data.push_back(recording::read_flow_curve_data(
        o.files[k], {o.phi.empty() ? std::nullopt : std::optional(o.phi[k]), o.ignore_errors, o.drop_unestimated, o.jammed_below},
        &dropped));
    if (dropped > 0) std::cerr << "rheochaos: warning: " << o.files[k] << ": dropped " << dropped << " point(s) whose error is nan\n";
  }
  const fit::FlowCurveStudy s = fit::study_flow_curves(data, o.study);
  const auto j = reports::to_json(s.flow, s.law_or_null(), s.units);
  if (!o.common.output_dir.empty()) {
    const auto dir = prepare_output_dir(o.common.output_dir);
    write_json_file(dir / "fit.json", j);
    recording::write_residuals(dir / "residuals.csv", data, s.flow);
    if (s.units && (s.law || data.size() == 1)) {
      std::ofstream(dir / "model.toml") << fit::model_file_text(s.flow, s.law_or_null(), *s.units,
                                                                 {"rheochaos fit flowcurve: read with --config FILE"});
    }
  }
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
  auto o = std::make_shared<FitFlowCurveOptions>();
  auto* sub = fit->add_subcommand("flowcurve", "Fit a per file (one per phi), b and c shared, to flow-curve CSVs");
  add_common_options(*sub, o->common);
  sub->add_option("files", o->files, "Flow-curve files (DEM flowcurve.csv or CSV with sigma, gdot[, sigma_err, gdot_err])")
      ->required()->check(CLI::ExistingFile);
  sub->add_option("--phi", o->phi, "Packing fraction of each file, in order (default: the files' '# phi:' line)")
      ->check(Finite);
  sub->add_flag("--ignore-errors", o->ignore_errors, "Unit weights; errors from the scatter (chi2/dof)");
  sub->add_flag("--drop-unestimated", o->drop_unestimated, "Drop points whose error is nan (too few samples)");
  sub->add_flag_callback("--no-law", [o] { o->study.fit_law = false; }, "Do not fit the a(phi) power law (done for 3 or more files)");
  sub->add_option("--density", o->study.density, "Mass density of the data (DEM: phi/(pi <r^2>)) for length units")
      ->check(Finite);
  sub->add_option("--jammed-below", o->jammed_below, "Points with rate <= this are jammed: constraints g(sigma) <= 0")
      ->check(Finite);
  sub->add_option("--constraint-tolerance", o->study.fit.constraint_tolerance,
                  "Tolerance of the jammed-point constraints (default: 1e-3 x the median flowing rate)")->check(Finite);
  registry.push_back({sub, [o] { return run(*o); }});

  auto g = std::make_shared<FitGammaOptions>();
  auto* gamma = fit->add_subcommand("gamma", "Fit Gamma to the mean strain rate after a stress step (time_series.csv)");
  add_common_options(*gamma, g->common);
  add_model_options(*gamma, g->model, /*with_gamma=*/false);
  gamma->add_option("file", g->file, "Time series (t, mean_gdot) of a model or DEM run")->required()->check(CLI::ExistingFile);
  gamma->add_option("--sigma-before", g->sigma_before, "Stress before the step (stationary flow)")->required()->check(Finite);
  gamma->add_option("--sigma", g->sigma, "Stress after the step")->required()->check(Finite);
  gamma->add_option("--t-step", g->t_step, "Time of the step in the file (rows up to it are dropped)")->check(Finite);
  gamma->add_option("--phi", g->phi, "Packing fraction")->check(Finite)->capture_default_str();
  gamma->add_option("--bc", g->bc, "Boundary condition: walls | top | plate")->capture_default_str();
  gamma->add_option("--length", g->length, "System size L")->check(Finite)->capture_default_str();
  gamma->add_option("--points", g->points, "Grid nodes")->capture_default_str();
  gamma->add_option("--plate-mass", g->plate_mass, "Plate mass per unit area (bc plate)")->check(Finite)->capture_default_str();
  gamma->add_option("--gamma-min", g->settings.gamma_min, "Smallest Gamma of the starting scan")->check(Finite)->capture_default_str();
  gamma->add_option("--gamma-max", g->settings.gamma_max, "Largest Gamma of the starting scan")->check(Finite)->capture_default_str();
  registry.push_back({gamma, [g] { return run_gamma(*g); }});
}

}  // namespace rheochaos::cli

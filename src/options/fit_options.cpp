#include "rheochaos/options/fit_options.hpp"

#include "rheochaos/base/validation.hpp"

namespace rheochaos::options {
namespace {
void require_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::invalid_argument("file '" + path + "' does not exist");
}
}  // namespace

void add_flow_curve_fit_options(OptionTable& t, FlowCurveFitRequest& r) {
  t.group("Options");
  t.positionals("files", r.files, "Flow-curve files (DEM flowcurve.csv or CSV with sigma, gdot[, sigma_err, gdot_err])");
  t.numbers("phi", r.phi, "Packing fraction of each file, in order (default: the files' '# phi:' line)");
  t.flag("ignore-errors", r.ignore_errors, "Unit weights; errors from the scatter (chi2/dof)");
  t.flag("drop-unestimated", r.drop_unestimated, "Drop points whose error is nan (too few samples)");
  t.flag("no-law", r.no_law, "Do not fit the a(phi) power law (done for 3 or more files)");
  t.number("density", r.density, "Mass density of the data (DEM: phi/(pi <r^2>)) for length units");
}

recording::FlowCurveReading FlowCurveFitRequest::reading(std::size_t k) const {
  if (density) base::require_positive("density", *density);
  if (!phi.empty() && phi.size() != files.size()) {
    throw std::invalid_argument("--phi given " + std::to_string(phi.size()) + " times for " +
                                std::to_string(files.size()) + " files (give it once per file, in order)");
  }
  require_file(files.at(k));
  return {phi.empty() ? std::nullopt : std::optional(phi[k]), ignore_errors, drop_unestimated};
}

void add_gamma_fit_options(OptionTable& t, GammaFitRequest& r) {
  add_model_options(t, r.model, /*with_gamma=*/false);
  t.group("Options");
  t.positional("file", r.file, "Time series (t, mean_gdot) of a model or DEM run");
  t.number("sigma-before", r.sigma_before, "Stress before the step (stationary flow)").required = true;
  t.number("sigma", r.sigma, "Stress after the step").required = true;
  t.number("t-step", r.t_step, "Time of the step in the file (rows up to it are dropped)");
  t.number("phi", r.phi, "Packing fraction");
  t.text("bc", r.bc, "Boundary condition: walls | top | plate");
  t.number("length", r.length, "System size L");
  t.integer("points", r.points, "Grid nodes");
  t.number("plate-mass", r.plate_mass, "Plate mass per unit area (bc plate)");
  t.number("gamma-min", r.settings.gamma_min, "Smallest Gamma of the starting scan");
  t.number("gamma-max", r.settings.gamma_max, "Largest Gamma of the starting scan");
}

fit::StepExperiment GammaFitRequest::experiment() const {
  require_file(file);
  fit::StepExperiment e;
  e.run.problem.phi = phi;
  e.run.problem.model = model.build();
  e.run.problem.bc = model::parse_boundary_condition(bc);
  e.run.problem.drive = base::Drive::constant(sigma);
  e.run.grid.length = length;
  e.run.grid.points = points;
  e.run.problem.plate_mass = plate_mass;
  e.sigma_before = sigma_before;
  return e;
}

}  // namespace rheochaos::options

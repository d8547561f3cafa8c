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
  t.positionals("files", r.files,
                "Flow-curve files (DEM flowcurve.csv, CSV with sigma, gdot[, sigma_err, gdot_err]) or LAMMPS logs of "
                "rate-controlled runs (one point each; the logs of one phi form one flow curve)");
  t.numbers("phi", r.phi, "Packing fraction of each file, in order (default: the files' '# phi:' line, a LAMMPS log's deck title)");
  t.flag("ignore-errors", r.ignore_errors, "Unit weights; errors from the scatter (chi2/dof)");
  t.flag("drop-unestimated", r.drop_unestimated, "Drop points whose error is nan (too few samples)");
  t.flag("no-law", r.no_law, "Do not fit the a(phi) power law (done for 3 or more files)");
  t.number("density", r.density, "Mass density of the data (DEM: phi/(pi <r^2>)) for length units");
  t.number("jammed-below", r.jammed_below, "Points with rate <= this are jammed: constraints g(sigma) <= 0");
  t.number("constraint-tolerance", r.constraint_tolerance,
           "Tolerance of the jammed-point constraints (default: 1e-3 x the median flowing rate)");
  t.text("format", r.format, "How the files are read: auto (a LAMMPS log by its banner) | csv | lammps");
  t.number("transient", r.lammps.transient, "LAMMPS logs: strain discarded before averaging the stress");
  t.integer("blocks", r.lammps.blocks, "LAMMPS logs: blocks for the stress's error bar");
}

recording::FlowCurveReading FlowCurveFitRequest::reading(std::size_t k) const {
  if (density) base::require_positive("density", *density);
  if (!phi.empty() && phi.size() != files.size()) {
    throw std::invalid_argument("--phi given " + std::to_string(phi.size()) + " times for " +
                                std::to_string(files.size()) + " files (give it once per file, in order)");
  }
  require_file(files.at(k));
  return {phi.empty() ? std::nullopt : std::optional(phi[k]), ignore_errors, drop_unestimated, jammed_below,
          recording::parse_data_format(format), lammps};
}

fit::FlowCurveStudySettings FlowCurveFitRequest::study() const {
  fit::FlowCurveStudySettings s;
  s.fit_law = !no_law;
  s.density = density;
  s.fit.constraint_tolerance = constraint_tolerance;
  return s;
}

void add_gamma_fit_options(OptionTable& t, GammaFitRequest& r) {
  add_model_options(t, r.model, /*with_gamma=*/false);
  t.group("Options");
  t.positional("file", r.file, "Time series (t, mean_gdot) of a model or DEM run, or a LAMMPS log (stress-control deck)");
  t.text("format", r.format, "How the file is read: auto (a LAMMPS log by its banner) | csv | lammps");
  t.text("from", r.from, "What the data are: step (the response to a stress step) | statistics (a stress-controlled run)");
  t.number("sigma-before", r.sigma_before, "Stress before the step (stationary flow; --from step)");
  t.text("errors", r.errors, "Error of Gamma (--from step): ar1 (residuals correlated in time, as a single run's) | independent");
  t.number("sigma", r.sigma, "Stress after the step, or the run's stress (--from statistics)").required = true;
  t.number("t-step", r.t_step, "Time of the step in the file (rows up to it are dropped; statistics: the start)");
  t.number("phi", r.phi, "Packing fraction");
  t.text("bc", r.bc, "Boundary condition: walls | top | plate");
  t.number("length", r.length, "System size L");
  t.integer("points", r.points, "Grid nodes");
  t.number("plate-mass", r.plate_mass, "Plate mass per unit area (bc plate)");
  t.number("gamma-min", r.gamma_min, "Smallest Gamma of the scan (default 1e-5 step, 1e-4 statistics)");
  t.number("gamma-max", r.gamma_max, "Largest Gamma of the scan (default 1)");
  t.number("transient", r.transient, "Model time before the statistics' samples (--from statistics)");
  t.integer("seed", r.seed, "Seed of the model runs' initial perturbation (--from statistics)");
  t.integer("scan-points", r.statistics.scan_points, "Points of the log scan of Gamma (--from statistics)");
  t.integer("blocks", r.statistics.statistics.blocks,
            "Blocks of the batch-means errors of mean, std and centroid (--from statistics)");
  t.flag("independent-statistics", r.independent_statistics,
         "chi2 without the statistics' block correlations (--from statistics; as before 2026-12-24)");
  t.number("omega-min", r.statistics.statistics.omega_min,
           "Lower edge of the band of the frequency statistic (--from statistics; angular, the file's time units)");
  t.number("omega-max", r.statistics.statistics.omega_max,
           "Upper edge of that band (0: the Nyquist frequency); for particle data, below their collisional noise");
  t.text("frequency", r.frequency,
         "Frequency statistic (--from statistics): peak (largest spectral peak) | centroid (spectral centroid, "
         "continuous: for chaotic runs) | none");
}

bool GammaFitRequest::from_statistics() const {
  if (from != "step" && from != "statistics") throw std::invalid_argument("--from '" + from + "' is not one of step, statistics");
  return from == "statistics";
}

recording::DataFormat GammaFitRequest::data_format() const { return recording::parse_data_format(format); }

fit::StepExperiment GammaFitRequest::experiment() const {
  require_file(file);
  if (sigma_before == 0.0) throw std::invalid_argument("--sigma-before is required with --from step");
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

fit::StressRunExperiment GammaFitRequest::statistics_experiment() const {
  if (seed < 0) throw std::invalid_argument("seed = " + std::to_string(seed) + " must be >= 0");
  fit::StressRunExperiment e;
  const fit::StepExperiment step = [&] {
    GammaFitRequest copy = *this;
    copy.sigma_before = sigma;  // unused: the run starts in stationary flow at sigma
    return copy.experiment();
  }();
  e.run = step.run;
  e.run.problem.initial.perturbation.seed = static_cast<std::uint64_t>(seed);
  e.transient = transient;
  return e;
}

fit::GammaFitSettings GammaFitRequest::step_settings() const {
  fit::GammaFitSettings s = settings;
  s.errors = fit::residual_correlation_from_name(errors);
  if (gamma_min) s.gamma_min = *gamma_min;
  if (gamma_max) s.gamma_max = *gamma_max;
  return s;
}

fit::GammaStatisticsSettings GammaFitRequest::statistics_settings() const {
  fit::GammaStatisticsSettings s = statistics;
  s.frequency = fit::frequency_statistic_from_name(frequency);
  s.correlated = !independent_statistics;
  if (gamma_min) s.gamma_min = *gamma_min;
  if (gamma_max) s.gamma_max = *gamma_max;
  return s;
}

}  // namespace rheochaos::options

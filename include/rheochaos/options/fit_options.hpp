#pragma once
// The options of `fit flowcurve FILE…` and `fit gamma FILE`.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/fit/flow_curve_study.hpp"
#include "rheochaos/fit/gamma_fit.hpp"
#include "rheochaos/fit/gamma_statistics_fit.hpp"
#include "rheochaos/fit/step_response.hpp"
#include "rheochaos/options/model_options.hpp"
#include "rheochaos/recording/fit_files.hpp"

namespace rheochaos::options {

struct FlowCurveFitRequest {
  std::vector<std::string> files;
  std::vector<double> phi;  // one per file, in order; empty: the files' "# phi:" lines
  bool ignore_errors = false, drop_unestimated = false, no_law = false;
  std::optional<double> density;
  std::optional<double> jammed_below;          // rate ≤ this: a jammed point (constraint g ≤ 0)
  std::optional<double> constraint_tolerance;  // τ of the jammed-point constraints
  std::string format = "auto";                 // auto | csv | lammps (recording::parse_data_format)
  recording::LammpsAveraging lammps;           // LAMMPS logs: transient strain, blocks
  // How file k is read; throws std::invalid_argument for a missing file, a --phi count that
  // does not match the files, a density that is not > 0 or an unknown --format.
  [[nodiscard]] recording::FlowCurveReading reading(std::size_t k) const;
  // The fit, law and units settings of fit::study_flow_curves.
  [[nodiscard]] fit::FlowCurveStudySettings study() const;
};
void add_flow_curve_fit_options(OptionTable& table, FlowCurveFitRequest& request);

struct GammaFitRequest {
  ModelRequest model;  // Γ is the unknown
  std::string file;
  std::string from = "step";  // step | statistics
  std::string format = "auto";  // auto | csv | lammps: how `file` is read
  double phi = 0.7975, sigma_before = 0.0, sigma = 0.0, t_step = 0.0, length = 10.0, plate_mass = 1.0;
  double transient = 100.0;   // statistics: model time dropped before the samples
  int points = 65, seed = 1;  // seed: the statistics runs' perturbation
  std::string bc = "walls";
  std::string errors = "ar1";  // step fit: ar1 | independent
  std::string frequency = "peak";  // statistics fit: none | peak | centroid
  bool independent_statistics = false;  // statistics fit: χ² without the block correlations
  std::optional<double> gamma_min, gamma_max;  // each fit's defaults otherwise
  fit::GammaFitSettings settings;
  fit::GammaStatisticsSettings statistics;
  // Throws std::invalid_argument for a missing file, an unknown --from, --sigma-before missing
  // with --from step.
  [[nodiscard]] bool from_statistics() const;
  [[nodiscard]] recording::DataFormat data_format() const;
  [[nodiscard]] fit::StepExperiment experiment() const;
  [[nodiscard]] fit::StressRunExperiment statistics_experiment() const;
  [[nodiscard]] fit::GammaFitSettings step_settings() const;
  [[nodiscard]] fit::GammaStatisticsSettings statistics_settings() const;
};
void add_gamma_fit_options(OptionTable& table, GammaFitRequest& request);

}  // namespace rheochaos::options

#pragma once
// The options of `fit flowcurve FILE…` and `fit gamma FILE`.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/fit/gamma_fit.hpp"
#include "rheochaos/fit/step_response.hpp"
#include "rheochaos/options/model_options.hpp"
#include "rheochaos/recording/fit_files.hpp"

namespace rheochaos::options {

struct FlowCurveFitRequest {
  std::vector<std::string> files;
  std::vector<double> phi;  // one per file, in order; empty: the files' "# phi:" lines
  bool ignore_errors = false, drop_unestimated = false, no_law = false;
  std::optional<double> density;
  // How file k is read; throws std::invalid_argument for a missing file, a --phi count that
  // does not match the files or a density that is not > 0.
  [[nodiscard]] recording::FlowCurveReading reading(std::size_t k) const;
};
void add_flow_curve_fit_options(OptionTable& table, FlowCurveFitRequest& request);

struct GammaFitRequest {
  ModelRequest model;  // Γ is the unknown
  std::string file;
  double phi = 0.7975, sigma_before = 0.0, sigma = 0.0, t_step = 0.0, length = 10.0, plate_mass = 1.0;
  int points = 65;
  std::string bc = "walls";
  fit::GammaFitSettings settings;
  [[nodiscard]] fit::StepExperiment experiment() const;
};
void add_gamma_fit_options(OptionTable& table, GammaFitRequest& request);

}  // namespace rheochaos::options

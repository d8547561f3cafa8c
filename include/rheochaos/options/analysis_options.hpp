#pragma once
// The options of the linear-analysis and time-series commands: flow curve, stability, phase
// diagram, spectrum. Each request holds what the user named; build()/settings() give the
// library's validated query (std::invalid_argument naming the option otherwise).
#include <string>
#include <vector>

#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/options/model_options.hpp"
#include "rheochaos/stability/phase_diagram_map.hpp"
#include "rheochaos/stability/point_analysis.hpp"

namespace rheochaos::options {

struct FlowCurveRequest {
  ModelRequest model;
  double phi = stability::path1_phi, sigma_min = 1e-3, sigma_max = 2.0;
  int points = 200;
  std::string spacing = "log";
  [[nodiscard]] std::vector<double> sigmas() const;
};
void add_flow_curve_options(OptionTable& table, FlowCurveRequest& request);

struct StabilityRequest {
  ModelRequest model;
  stability::PointQuery query;
  std::string state = "auto", bc = "walls";
  [[nodiscard]] stability::PointQuery build() const;
};
void add_stability_options(OptionTable& table, StabilityRequest& request);

struct PhaseDiagramRequest {
  ModelRequest model;
  stability::PhaseDiagramQuery query;
  std::string bc = "walls";
  bool plot = true;
  [[nodiscard]] stability::PhaseDiagramQuery build() const;
};
void add_phase_diagram_options(OptionTable& table, PhaseDiagramRequest& request);

struct SpectrumRequest {
  std::string file, column, method = "periodogram", window = "hann", detrend = "constant", average = "mean";
  std::size_t segment_length = 0;
  double resolution = 0.0, overlap = 0.5, prominence = 10.0;
  std::optional<double> t_min;
  bool resample = false;
  int bins_per_decade = 10;
  [[nodiscard]] analysis::SpectrumSettings settings() const;
};
void add_spectrum_options(OptionTable& table, SpectrumRequest& request);

}  // namespace rheochaos::options

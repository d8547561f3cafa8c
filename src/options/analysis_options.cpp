#include "rheochaos/options/analysis_options.hpp"

#include "rheochaos/base/sampling.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::options {
namespace {
const std::vector<std::string> boundary_conditions{"walls", "top", "plate", "rate"};
}

void add_flow_curve_options(OptionTable& t, FlowCurveRequest& r) {
  add_model_options(t, r.model, /*with_gamma=*/false);
  t.group("Options");
  t.number("phi", r.phi, "Packing fraction");
  t.number("sigma-min", r.sigma_min, "Smallest stress");
  t.number("sigma-max", r.sigma_max, "Largest stress");
  t.integer("points", r.points, "Number of stresses");
  t.text("spacing", r.spacing, "log | linear", {"log", "linear"});
}

std::vector<double> FlowCurveRequest::sigmas() const {
  if (sigma_min <= 0) throw std::invalid_argument("sigma min = " + base::format_value(sigma_min) + " must be > 0");
  return base::sample_range("sigma", sigma_min, sigma_max, points, spacing == "log");
}

void add_stability_options(OptionTable& t, StabilityRequest& r) {
  add_model_options(t, r.model);
  auto& q = r.query;
  t.group("Options");
  t.number("phi", q.phi, "Packing fraction");
  t.number("sigma", q.sigma, "Imposed stress (> 0)");
  t.number("k", q.k, "Wavenumber (>= 0)");
  t.text("state", r.state, "auto (flow if it exists) | flow | jammed", {"auto", "flow", "jammed"});
  t.text("bc", r.bc, "Boundary condition: walls | top | plate | rate", boundary_conditions);
  t.number("length", q.length, "System size L (> 0) for the lowest allowed wavenumber (default: infinite)");
  t.number("plate-mass", q.plate_mass, "Top plate mass per unit area (bc plate)");
  t.integer("k-points", q.k_points, "Also tabulate Omega(k) at this many k from 0");
  t.number("k-max", q.k_max, "Largest k of the table (0: 2 k_c)");
}

stability::PointQuery StabilityRequest::build() const {
  auto q = query;
  q.state = stability::parse_state_choice(state);
  q.bc = model::parse_boundary_condition(bc);
  return q;
}

void add_phase_diagram_options(OptionTable& t, PhaseDiagramRequest& r) {
  add_model_options(t, r.model);
  auto& q = r.query;
  t.group("Options");
  t.number("phi-min", q.phi_min, "Smallest packing fraction");
  t.number("phi-max", q.phi_max, "Largest packing fraction");
  t.integer("phi-points", q.phi_points, "Packing fractions on the grid");
  t.number("sigma-min", q.sigma_min, "Smallest stress of the path flow curves");
  t.number("sigma-max", q.sigma_max, "Largest stress");
  t.integer("path-points", q.path_points, "Stresses along each reference path");
  t.numbers("length", q.lengths, "Finite system sizes L; without values: none", /*may_be_empty=*/true);
  t.text("bc", r.bc, "Boundary condition for finite L: walls | top | plate | rate", boundary_conditions);
  t.number("plate-mass", q.plate_mass, "Top plate mass per unit area (bc plate)");
  t.flag("no-plot", r.plot, "Do not render the PNG figure", /*negated=*/true);
}

stability::PhaseDiagramQuery PhaseDiagramRequest::build() const {
  auto q = query;
  q.bc = model::parse_boundary_condition(bc);
  return q;
}

void add_spectrum_options(OptionTable& t, SpectrumRequest& r) {
  t.positional("file", r.file, "Time series CSV (t first or named 't')");
  t.text("column", r.column, "Column name or position from 1 (default mean_gdot, else the 2nd)");
  t.number("t-min", r.t_min, "Leave out rows before this time (transient)");
  t.text("method", r.method,
         "periodogram (Hann-windowed; lines) | welch (averaged; noise) | autocorrelation (the paper's definition)",
         {"periodogram", "welch", "autocorrelation"});
  t.integer("segment-length", r.segment_length, "Welch: samples per segment (0: N/4)");
  t.number("resolution", r.resolution, "Wanted resolution in omega: refuses shorter series; sets Welch's segments");
  t.number("overlap", r.overlap, "Welch: overlap fraction of segments");
  t.text("window", r.window, "boxcar | hann | hamming | blackman");
  t.text("detrend", r.detrend, "none | constant | linear");
  t.text("average", r.average, "Welch: mean | median");
  t.number("prominence", r.prominence, "Peak: minimum C / local background");
  t.integer("bins-per-decade", r.bins_per_decade, "Log-binned output (--output)");
  t.flag("resample", r.resample, "Interpolate non-uniformly sampled data (else refused)");
}

analysis::SpectrumSettings SpectrumRequest::settings() const {
  if (bins_per_decade < 1) {
    throw std::invalid_argument("--bins-per-decade " + std::to_string(bins_per_decade) + " must be >= 1");
  }
  analysis::SpectrumSettings s;
  s.method = analysis::parse_spectrum_method(method);
  s.welch = {segment_length, resolution, overlap, analysis::parse_window(window), analysis::parse_detrend(detrend),
             analysis::parse_averaging(average)};
  s.peaks.min_prominence = prominence;
  return s;
}

}  // namespace rheochaos::options

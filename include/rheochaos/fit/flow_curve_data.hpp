#pragma once
// Measured points (σ, γ̇) of one flow curve at one packing fraction, with optional standard
// errors of both: what the flow-curve fit takes, whatever file it came from (the DEM's
// flowcurve.csv, a plain CSV, LAMMPS output — the readers live in io/ and the apps).
#include <limits>
#include <string>
#include <vector>

namespace rheochaos::fit {

struct FlowCurveData {
  double phi = std::numeric_limits<double>::quiet_NaN();  // NaN: not known (no a(φ) law then)
  std::vector<double> sigma;      // shear stress, > 0
  std::vector<double> gdot;       // strain rate, > 0 (flowing points; any finite value if jammed)
  std::vector<double> sigma_err;  // empty (exact) or one standard error ≥ 0 per point
  std::vector<double> gdot_err;   // empty (exact) or one standard error ≥ 0 per point
  // Empty (every point flows) or one flag per point: true for a point on the jammed side — at
  // rest (γ̇ ≈ 0) at σ > 0. Such a point is no rate to fit but a constraint g(σ) ≤ 0 of the
  // model's flow curve (flow_curve_fit.hpp); its γ̇ and errors are not used.
  std::vector<bool> jammed;
  std::string source;             // where the data came from, for messages (e.g. a file name)

  [[nodiscard]] std::size_t size() const { return sigma.size(); }
  [[nodiscard]] bool has_errors() const { return !sigma_err.empty() || !gdot_err.empty(); }
  [[nodiscard]] bool is_jammed(std::size_t i) const { return !jammed.empty() && jammed[i]; }
  [[nodiscard]] std::size_t jammed_count() const;
  // Throws std::invalid_argument naming the source, point and value: sizes that disagree, a σ
  // that is not finite or ≤ 0, a γ̇ that is not finite, a flowing point's γ̇ ≤ 0 (a jammed
  // point that is not flagged: flag it, e.g. mark_jammed_below, so it enters as a constraint
  // g(σ) ≤ 0 and not as a zero), an error of a flowing point that is negative or not finite, a
  // flowing point whose errors are both 0 while others have errors, φ outside (0, 1).
  void validate() const;
  // The documented rule of the CLI's --jammed-below: flags every point with γ̇ ≤ rate (e.g. the
  // stress-controlled points of a DEM scan that came to rest; choose rate well below the smallest
  // flowing rate) as jammed, in addition to those already flagged, and returns how many it flagged.
  std::size_t mark_jammed_below(double rate);
  // Removes the points whose error (of σ or γ̇) is NaN — the DEM writes NaN where a point had
  // too few samples for its blocks — and returns how many were removed.
  std::size_t drop_unestimated_errors();
};

}  // namespace rheochaos::fit

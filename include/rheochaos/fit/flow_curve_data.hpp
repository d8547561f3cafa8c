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
  std::vector<double> gdot;       // strain rate, > 0 (flowing points)
  std::vector<double> sigma_err;  // empty (exact) or one standard error ≥ 0 per point
  std::vector<double> gdot_err;   // empty (exact) or one standard error ≥ 0 per point
  std::string source;             // where the data came from, for messages (e.g. a file name)

  [[nodiscard]] std::size_t size() const { return sigma.size(); }
  [[nodiscard]] bool has_errors() const { return !sigma_err.empty() || !gdot_err.empty(); }
  // Throws std::invalid_argument naming the source, point and value: sizes that disagree, a σ
  // that is not finite or ≤ 0, a γ̇ that is not finite or ≤ 0 (a jammed point: it would enter
  // as a constraint g(σ) ≤ 0, not as data, and that is not implemented), an error that is negative or not
  // finite, a point whose errors are both 0 while others have errors, φ outside (0, 1).
  void validate() const;
  // Removes the points whose error (of σ or γ̇) is NaN — the DEM writes NaN where a point had
  // too few samples for its blocks — and returns how many were removed.
  std::size_t drop_unestimated_errors();
};

}  // namespace rheochaos::fit

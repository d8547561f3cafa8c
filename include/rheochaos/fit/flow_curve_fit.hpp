#pragma once
// Weighted nonlinear least-squares fit of the flow curve γ̇ = a σ^½ − b σ + c σ² to measured
// points: one a per data set (one per packing fraction), b and c shared, bounded by their
// physics (a ≥ 0, b ≥ 0, c > 0; see least_squares.hpp for the active-set method).
//
// Residuals rᵢ = (γ̇ᵢ − g(σᵢ))/sᵢ with the effective variance of a point whose σ and γ̇ both
// carry errors (Orear's method, continued to second order so that a point at an extremum of
// g — where g' = 0 — keeps a finite weight):
//   sᵢ² = e_γ̇ᵢ² + g'(σᵢ)² e_σᵢ² + ½ g''(σᵢ)² e_σᵢ⁴,
// the variance of g(σᵢ + ε) − γ̇ᵢ for Gaussian ε of width e_σᵢ, to second order in ε. sᵢ depends
// on the parameters, and the Jacobian includes that dependence. Without errors every point has
// weight 1 and the covariance is scaled by χ²/dof (the scatter of the data estimates the
// error); with errors it is not, and χ²/dof measures the fit's quality.
//
// Jammed points (FlowCurveData::jammed: at rest at σ > 0) are constraints g(σⱼ) ≤ 0, not zeros:
// each adds the one-sided penalty residual pⱼ = W h(g(σⱼ)/τ), a smooth hinge with h(u) = 0 for
// u ≤ 0 (no cost while the constraint holds), u²/2 for 0 < u < 1 and u − ½ beyond (h and h′
// continuous, so the Jacobian is). τ is the constraint tolerance (settings; by default 10⁻³ of
// the median |γ̇| of the flowing points). The weight starts at W = 1 (a violation by τ costs
// W²/4 in χ², as much as a data point ½σ off) and, while a constraint is violated by more than
// τ/100 at the solution (data that pull hard against it), grows ×10 and the fit is re-solved
// from there (penalty continuation, W ≤ 10⁶): an active constraint ends violated by at most
// ~τ/100 (the fit reports g at every constraint). Penalties are not data: χ² sums the flowing
// points only; an active constraint (g(σⱼ) > 0 at the solution, the penalty engaged) counts as
// an equation, dof = points − parameters + active constraints. Like a bound, a constraint does
// not enter the covariance (that of the data's Jacobian): the interval of a parameter pressed
// against an active constraint is one-sided.
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/fit/flow_curve_data.hpp"
#include "rheochaos/fit/least_squares.hpp"

namespace rheochaos::fit {

struct Estimate {
  double value = 0.0;
  double error = 0.0;     // standard error (NaN where it cannot be estimated)
  bool at_bound = false;  // the fit ran to the parameter's bound (its interval is one-sided)
};

struct FlowCurveFitSettings {
  LeastSquaresSettings solver;
  std::optional<double> constraint_tolerance;  // τ of the jammed-point penalties (rate units), > 0
};

// One jammed point at the solution.
struct FlowCurveConstraint {
  std::size_t set = 0;  // index of its data set
  double sigma = 0.0;
  double g = 0.0;       // the fitted flow curve g(σ) there (≤ 0 when the constraint holds)
  bool active = false;  // the constraint binds: g(σ) > 0 by a fraction of τ, penalty engaged
};

struct FlowCurveFit {
  std::vector<std::string> sources;  // per data set, in the order given
  std::vector<double> phi;           // per data set (NaN where unknown)
  std::vector<Estimate> a;           // per data set
  Estimate b, c;
  Estimate sigma_c;                  // critical stress b/(6c), error propagated from (b, c)
  // Order of the parameters in covariance and correlation: a₁ … a_N, b, c.
  std::vector<std::string> parameter_names;
  std::vector<double> covariance;    // row-major, (N+2)², scaled by χ²/dof without errors
  std::vector<double> correlation;   // row-major, (N+2)²
  double chi2 = 0.0;
  std::size_t points = 0;            // flowing points (the data)
  std::vector<FlowCurveConstraint> constraints;  // the jammed points, in the order of the data
  double constraint_tolerance = 0.0;             // τ used (0 without constraints)
  std::size_t active_constraints = 0;
  std::size_t dof = 0;               // points − parameters + active constraints
  double chi2_dof = 0.0;             // NaN for dof = 0
  bool errors_given = false;         // weights from the data's errors (else unit weights)
  bool converged = false;
  std::string why;                   // how the solver stopped
  std::size_t iterations = 0;
  std::vector<std::vector<double>> residuals;  // per data set, per flowing point: rᵢ (normalised)
  std::vector<std::vector<double>> fitted;     // per data set, per flowing point: g(σᵢ) of the fit
  std::vector<std::string> warnings;           // e.g. a parameter at its bound

  // b and c at their bounds, or not converged: the set does not define a valid model.
  [[nodiscard]] bool valid_model() const { return converged && !c.at_bound; }
};

// Throws std::invalid_argument for bad input (see FlowCurveData::validate; data sets that
// mix points with and without errors; fewer points than parameters) or data that do not
// determine a parameter (the message names it, e.g. "b"). A fit that does not converge is
// returned with converged = false, the best point found and `why`.
[[nodiscard]] FlowCurveFit fit_flow_curves(const std::vector<FlowCurveData>& data,
                                           const FlowCurveFitSettings& settings = {});

}  // namespace rheochaos::fit

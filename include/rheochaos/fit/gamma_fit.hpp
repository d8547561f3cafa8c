#pragma once
// Γ from the strain-rate response to a stress step: minimise χ²(Γ) = Σ ((γ̇ᵢ − γ̇_model(tᵢ; Γ))/eᵢ)²
// where γ̇_model integrates the model inside the objective (step_response.hpp). The integration
// is deterministic and run at tight tolerances, so χ² is a smooth function of Γ and the
// Jacobian is a central difference in ln Γ; the fit is in x = ln Γ (Γ > 0 by construction; a
// scale parameter), started from the best point of a logarithmic scan over [gamma_min,
// gamma_max]. Errors (delta method for Γ from ln Γ): by default for AR(1) noise
// (serial_correlation.hpp), because the residuals of a run's time series are correlated over
// many samples and the covariance (JᵀJ)⁻¹ would understate the error by the square root of
// their correlation time; `independent` is that covariance, scaled by χ²/dof without data
// errors. The profile-likelihood interval is where χ² rises by the same variance factor (1 for
// independent residuals with right errors) — with one parameter the profile is χ² itself.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/fit/least_squares.hpp"
#include "rheochaos/fit/serial_correlation.hpp"
#include "rheochaos/fit/step_response.hpp"

namespace rheochaos::fit {

struct StepResponseData {
  std::vector<double> t;         // time since the step, > 0, strictly increasing
  std::vector<double> gdot;      // mean strain rate
  std::vector<double> gdot_err;  // empty (unit weights) or one error > 0 per point
  std::string source;
  // Throws std::invalid_argument naming the source, point and value.
  void validate() const;
};

enum class ResidualCorrelation {
  ar1,          // serially correlated residuals (a single run's time series), as AR(1) noise
  independent,  // independent residuals: (JᵀJ)⁻¹, × χ²/dof without data errors
};

// "ar1" | "independent"; throws std::invalid_argument naming any other value.
[[nodiscard]] ResidualCorrelation residual_correlation_from_name(const std::string& name);

struct GammaFitSettings {
  double gamma_min = 1e-5, gamma_max = 1.0;  // range of the starting scan
  int scan_points = 11;
  double rtol = 1e-9, atol = 1e-12;          // of the model integrations (override run.solver's)
  double difference_step = 1e-4;             // in ln Γ, for the Jacobian
  bool profile = true;                       // compute the profile-likelihood interval
  ResidualCorrelation errors = ResidualCorrelation::ar1;
  LeastSquaresSettings solver;
};

struct GammaFit {
  Estimate gamma;  // Γ and its standard error (Γ · error of ln Γ), as `settings.errors` says
  // What gamma.error is: settings.errors, but independent (with a warning) for ar1 on data
  // that are not uniformly sampled, whose lags are not sample indices.
  ResidualCorrelation errors_from = ResidualCorrelation::ar1;
  double gamma_err_independent = std::numeric_limits<double>::quiet_NaN();  // the (JᵀJ)⁻¹ error, for comparison
  SerialCorrelation correlation;  // of the residuals at the solution (lag 1, correlation time, variance ratio)
  double profile_lo = std::numeric_limits<double>::quiet_NaN();  // χ² = χ²_min + Δ below and
  double profile_hi = std::numeric_limits<double>::quiet_NaN();  // above Γ (NaN: not computed/found)
  double chi2 = 0.0, chi2_dof = 0.0;
  std::size_t dof = 0, points = 0;
  bool errors_given = false;
  bool converged = false;
  std::string why;
  std::size_t integrations = 0;    // model runs used
  std::vector<double> model_gdot;  // the fitted model at the data's times
  std::vector<double> residuals;   // normalised
  std::vector<std::string> warnings;
};

// Throws std::invalid_argument for bad data or experiments (StepResponseData::validate,
// StepExperiment::validate, fewer than 2 points), and what the model integration throws.
[[nodiscard]] GammaFit fit_gamma_step(const StepResponseData& data, const StepExperiment& experiment,
                                      const GammaFitSettings& settings = {});

}  // namespace rheochaos::fit

#include "rheochaos/fit/gamma_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/numerics/roots.hpp"

namespace rheochaos::fit {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// The model at ln Γ, counted, with the last evaluation cached (GSL asks for f and J at one x).
// Below the lower end `floor` of ln Γ the model is that at the floor: GSL's unconstrained
// steps (the active set cuts them back only afterwards) then see a flat χ² there instead of
// integrating ever stiffer models on the way to Γ = 0.
struct Model {
  const StepExperiment& experiment;
  const std::vector<double>& times;
  double floor = -std::numeric_limits<double>::infinity();
  std::size_t runs = 0;
  double cached_x = nan;
  std::vector<double> cached;

  const std::vector<double>& at(double x) {
    x = std::max(x, floor);
    if (x != cached_x) {
      cached = step_response(experiment, std::exp(x), times);
      cached_x = x;
      ++runs;
    }
    return cached;
  }
};

}  // namespace

ResidualCorrelation residual_correlation_from_name(const std::string& name) {
  if (name == "ar1") return ResidualCorrelation::ar1;
  if (name == "independent") return ResidualCorrelation::independent;
  throw std::invalid_argument("errors = '" + name + "' is not one of ar1, independent");
}

void StepResponseData::validate() const {
  const std::string name = source.empty() ? std::string("step response") : source;
  if (t.size() != gdot.size()) throw std::invalid_argument(name + ": " + std::to_string(t.size()) + " times but " + std::to_string(gdot.size()) + " rates");
  if (!gdot_err.empty() && gdot_err.size() != t.size()) throw std::invalid_argument(name + ": errors for " + std::to_string(gdot_err.size()) + " of " + std::to_string(t.size()) + " points");
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::string where = name + ", point " + std::to_string(i + 1);
    if (!std::isfinite(t[i]) || t[i] <= 0.0 || (i > 0 && !(t[i] > t[i - 1]))) {
      throw std::invalid_argument(where + ": t = " + base::format_value(t[i]) + " (times after the step must be > 0 and increase)");
    }
    if (!std::isfinite(gdot[i])) throw std::invalid_argument(where + ": strain rate = " + base::format_value(gdot[i]) + " is not finite");
    if (!gdot_err.empty() && !(std::isfinite(gdot_err[i]) && gdot_err[i] > 0.0)) {
      throw std::invalid_argument(where + ": rate error = " + base::format_value(gdot_err[i]) + " must be finite and > 0");
    }
  }
}

GammaFit fit_gamma_step(const StepResponseData& data, const StepExperiment& experiment, const GammaFitSettings& settings) {
  data.validate();
  experiment.validate();
  if (data.t.size() < 2) {
    throw std::invalid_argument("Gamma fit: " + std::to_string(data.t.size()) + " points (need at least 2 for one parameter and its error)");
  }
  if (!(settings.gamma_min > 0.0 && settings.gamma_max > settings.gamma_min) || settings.scan_points < 2) {
    throw std::invalid_argument("Gamma fit: the scan needs 0 < gamma_min < gamma_max and at least 2 points");
  }
  StepExperiment tight = experiment;
  tight.run.solver.rtol = settings.rtol;
  tight.run.solver.atol = settings.atol;
  const double lo = std::log(settings.gamma_min), hi = std::log(settings.gamma_max);
  Model model{tight, data.t, lo, 0, nan, {}};
  const std::size_t n = data.t.size();
  const auto error = [&](std::size_t i) { return data.gdot_err.empty() ? 1.0 : data.gdot_err[i]; };
  const auto chi2_at = [&](double x) {
    const auto& m = model.at(x);
    double chi2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) chi2 += std::pow((data.gdot[i] - m[i]) / error(i), 2);
    return chi2;
  };

  // Start: the best point of a logarithmic scan.
  double start = lo, best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < settings.scan_points; ++k) {
    const double x = lo + (hi - lo) * k / (settings.scan_points - 1);
    const double c = chi2_at(x);
    if (c < best) best = c, start = x;
  }

  LeastSquaresProblem problem;
  problem.parameter_names = {"ln Gamma"};
  problem.residuals = n;
  // Γ ≥ gamma_min: data that favour ever faster relaxation (no visible transient) would
  // otherwise send ln Γ to −∞, where the integrations stiffen without end and Γ underflows.
  problem.lower_bounds = {lo};
  problem.residual = [&](std::span<const double> x, std::span<double> f) {
    const auto& m = model.at(x[0]);
    for (std::size_t i = 0; i < n; ++i) f[i] = (data.gdot[i] - m[i]) / error(i);
  };
  problem.jacobian = [&](std::span<const double> x, JacobianView jacobian) {
    // Central differences; one-sided (forward) where x − h is below the floor; 0 below it.
    const double h = settings.difference_step;
    if (x[0] < lo) {
      for (std::size_t i = 0; i < n; ++i) jacobian(i, 0) = 0.0;
      return;
    }
    const double left = std::max(x[0] - h, lo), right = x[0] + h;
    const std::vector<double> up = model.at(right);
    const std::vector<double>& down = model.at(left);
    for (std::size_t i = 0; i < n; ++i) jacobian(i, 0) = -(up[i] - down[i]) / (right - left) / error(i);
  };
  const LeastSquaresResult solution = solve_least_squares(problem, {start}, settings.solver);

  GammaFit fit;
  fit.points = n;
  fit.dof = solution.dof;
  fit.errors_given = !data.gdot_err.empty();
  fit.chi2 = chi2_at(solution.x[0]);
  fit.chi2_dof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : nan;
  fit.converged = solution.converged;
  fit.why = solution.why;
  const double chi2_scale = fit.errors_given ? 1.0 : fit.chi2_dof;
  const double x_hat = solution.x[0];
  const double x_err_independent = std::sqrt(solution.covariance[0] * chi2_scale);
  fit.errors_from = settings.errors;
  double scale = chi2_scale;  // the variance factor over (JᵀJ)⁻¹, and the profile's Δχ²
  const bool jacobian_nonzero = std::any_of(solution.jacobian.begin(), solution.jacobian.end(), [](double j) { return j != 0.0; });
  // AR(1) lags are sample indices: only for uniformly sampled data (to 10⁻⁶ of the spacing;
  // a DEM clock drifts by ~10⁻¹¹).
  const bool uniform = n >= 3 && analysis::uniformly_sampled(data.t);
  if (solution.undetermined.empty() && fit.dof > 0 && jacobian_nonzero && uniform) {
    fit.correlation = ar1_serial_correlation(solution.jacobian, std::span<const double>(solution.residuals.data(), n));
    if (settings.errors == ResidualCorrelation::ar1) scale = chi2_scale * fit.correlation.variance_ratio;
  } else if (settings.errors == ResidualCorrelation::ar1 && !uniform && n >= 3) {
    fit.errors_from = ResidualCorrelation::independent;
    fit.correlation.lag1 = fit.correlation.correlation_samples = fit.correlation.variance_ratio = nan;
    fit.warnings.push_back("the data are not uniformly sampled: gamma_err is for independent residuals, which a "
                           "single run's correlated noise makes too small (use repeated runs, or uniform samples)");
  }
  const double x_err = std::sqrt(solution.covariance[0] * scale);
  fit.gamma_err_independent = std::exp(x_hat) * x_err_independent;
  // At the bound: held there by the active set, or stopped by GSL a hair above it.
  const bool at_bound = (!solution.at_bound.empty() && solution.at_bound[0]) || x_hat - lo < 1e-6;
  if (at_bound && !fit.converged && chi2_at(lo + settings.difference_step) > chi2_at(lo)) {
    // GSL cannot go below the floor (χ² is flat there) and reports no progress with a
    // gradient that does not vanish; χ² rising inward makes the bound the constrained minimum.
    fit.converged = true;
    fit.why = "at the lower bound gamma_min (chi2 rises towards larger Gamma)";
  }
  fit.gamma = Estimate{std::exp(x_hat), std::exp(x_hat) * x_err, at_bound};
  fit.model_gdot = model.at(x_hat);
  for (std::size_t i = 0; i < n; ++i) fit.residuals.push_back((data.gdot[i] - fit.model_gdot[i]) / (error(i) * std::sqrt(chi2_scale)));
  if (!solution.undetermined.empty()) fit.warnings.push_back("the data do not determine Gamma (the response does not depend on it here)");
  if (at_bound) {
    fit.warnings.push_back("Gamma ran to the lower end of its range, gamma_min = " + base::format_value(settings.gamma_min) +
                           ": the data give only an upper limit (the profile's upper end)");
  } else if (x_hat <= lo || x_hat >= hi) {
    fit.warnings.push_back("Gamma = " + base::format_value(fit.gamma.value) + " lies at or beyond the scanned range [" +
                           base::format_value(settings.gamma_min) + ", " + base::format_value(settings.gamma_max) + "]");
  }
  if (settings.profile && fit.converged) {
    // Where χ² rises by Δ: step out from the minimum by multiples of the error (at most one
    // unit of ln Γ: at the bound the error can be huge or undefined) until it does, then Brent
    // on the bracket (each evaluation is one integration). Never below gamma_min.
    const double step = std::isfinite(x_err) && x_err > 0.0 ? std::min(x_err, 1.0) : 1.0;
    const double target = fit.chi2 + scale;
    const auto rise = [&](double x) { return chi2_at(x) - target; };
    for (const int side : {-1, 1}) {
      if (side < 0 && at_bound) continue;  // no lower end: the bound is the best point
      const auto out = [&](int k) { return std::max(lo, x_hat + side * step * std::pow(2.0, k)); };
      double inner = x_hat, outer = out(0);
      for (int k = 1; k < 9 && rise(outer) < 0.0 && outer > lo; ++k) {
        inner = outer;
        outer = out(k);
      }
      if (rise(outer) < 0.0) continue;
      const double root = numerics::find_root(rise, std::min(inner, outer), std::max(inner, outer),
                                              numerics::Tolerance{1e-4 * step, 0.0, 60});
      (side < 0 ? fit.profile_lo : fit.profile_hi) = std::exp(root);
    }
  }
  fit.integrations = model.runs;
  if (fit.errors_given && fit.dof > 0 && fit.chi2_dof > 1.0 + 3.0 * std::sqrt(2.0 / static_cast<double>(fit.dof))) {
    fit.warnings.push_back("chi2/dof = " + base::format_value(fit.chi2_dof) +
                           ": the model's step response does not describe the data within their errors");
  }
  if (fit.correlation.variance_ratio > 4.0) {  // false for NaN
    fit.warnings.push_back("the residuals are serially correlated (lag-1 autocorrelation " + base::format_value(fit.correlation.lag1) +
                           "): independent errors would be " + base::format_value(std::sqrt(fit.correlation.variance_ratio)) +
                           (settings.errors == ResidualCorrelation::ar1 ? " times too small; gamma_err allows for it (AR(1) noise)"
                                                                               : " times too small (use --errors ar1)"));
  }
  if (!fit.converged) fit.warnings.push_back("the Gamma fit did not converge: " + fit.why);
  return fit;
}

}  // namespace rheochaos::fit

#include "rheochaos/fit/flow_curve_fit.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/model/critical_coefficients.hpp"
#include "rheochaos/model/flow_curve.hpp"

namespace rheochaos::fit {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// One point with the derivatives of γ̇, dγ̇/dσ and d²γ̇/dσ² with respect to (a, b, c). The law
// is linear in its coefficients, so these are the model's own flow curves with unit
// coefficients — (1, 0, 0), (0, 1, 0), (0, 0, 1) — evaluated once.
struct Point {
  std::size_t set = 0;
  double sigma = 0.0, gdot = 0.0, sigma_err = 0.0, gdot_err = 0.0;
  std::array<double, 3> value{}, slope{}, curvature{};
};

// The flowing points (jammed = false) or the jammed ones (jammed = true) of every set.
std::vector<Point> flatten(const std::vector<FlowCurveData>& data, bool jammed) {
  const std::array<model::FlowCurve, 3> unit{model::FlowCurve{1.0, 0.0, 0.0}, model::FlowCurve{0.0, 1.0, 0.0},
                                             model::FlowCurve{0.0, 0.0, 1.0}};
  std::vector<Point> points;
  for (std::size_t d = 0; d < data.size(); ++d) {
    for (std::size_t i = 0; i < data[d].size(); ++i) {
      if (data[d].is_jammed(i) != jammed) continue;
      Point p;
      p.set = d;
      p.sigma = data[d].sigma[i];
      p.gdot = data[d].gdot[i];
      p.sigma_err = data[d].sigma_err.empty() ? 0.0 : data[d].sigma_err[i];
      p.gdot_err = data[d].gdot_err.empty() ? 0.0 : data[d].gdot_err[i];
      for (std::size_t k = 0; k < 3; ++k) {
        p.value[k] = unit[k].strain_rate(p.sigma);
        p.slope[k] = unit[k].strain_rate_slope(p.sigma);
        p.curvature[k] = unit[k].strain_rate_curvature(p.sigma);
      }
      points.push_back(p);
    }
  }
  return points;
}

// Parameter vector x = (a₁ … a_N, b, c): the indices of a point's (a, b, c).
std::array<std::size_t, 3> indices(const Point& p, std::size_t sets) { return {p.set, sets, sets + 1}; }

struct Objective {
  const std::vector<Point>& points;
  std::size_t sets;
  bool weighted;

  [[nodiscard]] model::FlowCurve curve(std::span<const double> x, const Point& p) const {
    return model::FlowCurve{x[p.set], x[sets], x[sets + 1]};
  }

  // Residual r and, if wanted, its gradient with respect to the point's (a, b, c).
  double residual(std::span<const double> x, const Point& p, std::array<double, 3>* gradient) const {
    const model::FlowCurve fc = curve(x, p);
    const double g = fc.strain_rate(p.sigma);
    if (!weighted) {
      if (gradient) *gradient = {-p.value[0], -p.value[1], -p.value[2]};
      return p.gdot - g;
    }
    const double slope = fc.strain_rate_slope(p.sigma), curvature = fc.strain_rate_curvature(p.sigma);
    const double ex2 = p.sigma_err * p.sigma_err;
    const double variance = p.gdot_err * p.gdot_err + slope * slope * ex2 + 0.5 * curvature * curvature * ex2 * ex2;
    const double s = std::sqrt(variance);
    const double r = (p.gdot - g) / s;
    if (gradient) {
      for (std::size_t k = 0; k < 3; ++k) {
        const double dvariance = 2.0 * slope * ex2 * p.slope[k] + curvature * ex2 * ex2 * p.curvature[k];
        (*gradient)[k] = -p.value[k] / s - 0.5 * r * dvariance / variance;
      }
    }
    return r;
  }

  // Penalty of a jammed point, h(g/τ) (see the header), and its gradient.
  double penalty(std::span<const double> x, const Point& p, double tau, double weight,
                 std::array<double, 3>* gradient) const {
    const double u = curve(x, p).strain_rate(p.sigma) / tau;
    const double h = u <= 0.0 ? 0.0 : (u < 1.0 ? 0.5 * u * u : u - 0.5);
    const double dh = u <= 0.0 ? 0.0 : std::min(u, 1.0);
    if (gradient) {
      for (std::size_t k = 0; k < 3; ++k) (*gradient)[k] = weight * dh * p.value[k] / tau;
    }
    return weight * h;
  }
};

double median_rate(const std::vector<Point>& points) {
  std::vector<double> r;
  for (const auto& p : points) r.push_back(std::fabs(p.gdot));
  std::nth_element(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(r.size() / 2), r.end());
  return r[r.size() / 2];
}

// Start: the linear least-squares solution with weights 1/e_γ̇ (or relative weights 1/|γ̇|
// without rate errors), moved into the bounds.
std::vector<double> linear_start(const std::vector<Point>& points, std::size_t sets) {
  const auto n = static_cast<Eigen::Index>(points.size());
  const auto p = static_cast<Eigen::Index>(sets + 2);
  double typical = 0.0;
  for (const auto& pt : points) typical = std::max(typical, std::fabs(pt.gdot));
  Eigen::MatrixXd design = Eigen::MatrixXd::Zero(n, p);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Point& pt = points[static_cast<std::size_t>(i)];
    const double scale = pt.gdot_err > 0 ? pt.gdot_err : std::max(std::fabs(pt.gdot), 1e-6 * typical + 1e-300);
    const auto idx = indices(pt, sets);
    for (std::size_t k = 0; k < 3; ++k) design(i, static_cast<Eigen::Index>(idx[k])) = pt.value[k] / scale;
    rhs[i] = pt.gdot / scale;
  }
  const Eigen::VectorXd solution = design.colPivHouseholderQr().solve(rhs);
  std::vector<double> start(static_cast<std::size_t>(p));
  for (Eigen::Index j = 0; j < p; ++j) {
    const double v = solution[j];
    start[static_cast<std::size_t>(j)] = std::isfinite(v) ? std::max(v, 0.0) : 0.0;
  }
  return start;
}

std::string parameter_label(const std::vector<FlowCurveData>& data, std::size_t d) {
  if (data.size() == 1) return "a";
  if (!std::isnan(data[d].phi)) return "a(phi=" + base::format_value(data[d].phi) + ")";
  return "a(" + (data[d].source.empty() ? "data set " + std::to_string(d + 1) : data[d].source) + ")";
}

}  // namespace

FlowCurveFit fit_flow_curves(const std::vector<FlowCurveData>& data, const FlowCurveFitSettings& settings) {
  if (data.empty()) throw std::invalid_argument("flow-curve fit: no data sets");
  for (const auto& d : data) d.validate();
  const bool weighted = data.front().has_errors();
  for (const auto& d : data) {
    if (d.has_errors() != weighted) {
      throw std::invalid_argument("flow-curve fit: " + data.front().source + (weighted ? " has" : " has no") +
                                  " error columns but " + d.source + (weighted ? " has none" : " has") +
                                  "; fit data sets with errors and without separately");
    }
  }
  const std::size_t sets = data.size(), p = sets + 2;
  const std::vector<Point> points = flatten(data, false);
  const std::vector<Point> jammed = flatten(data, true);
  if (points.size() < p) {
    throw std::invalid_argument("flow-curve fit: " + std::to_string(points.size()) + " points" +
                                (jammed.empty() ? "" : " (flowing; the " + std::to_string(jammed.size()) +
                                                           " jammed ones are constraints, not data)") + " for " +
                                std::to_string(p) + " parameters (a per data set, b, c): need at least " +
                                std::to_string(p));
  }

  LeastSquaresProblem problem;
  for (std::size_t d = 0; d < sets; ++d) problem.parameter_names.push_back(parameter_label(data, d));
  problem.parameter_names.insert(problem.parameter_names.end(), {"b", "c"});
  problem.residuals = points.size() + jammed.size();
  problem.penalties = jammed.size();
  problem.lower_bounds.assign(p, 0.0);
  const Objective objective{points, sets, weighted};
  double tau = 0.0;
  if (!jammed.empty()) {
    if (settings.constraint_tolerance) base::require_positive("constraint tolerance", *settings.constraint_tolerance);
    tau = settings.constraint_tolerance ? *settings.constraint_tolerance : 1e-3 * median_rate(points);
    if (!(tau > 0.0)) throw std::invalid_argument("flow-curve fit: the flowing points' median rate is 0: give a constraint tolerance");
  }
  const std::size_t n = points.size();
  double weight = 1.0;
  problem.residual = [&](std::span<const double> x, std::span<double> f) {
    for (std::size_t i = 0; i < n; ++i) f[i] = objective.residual(x, points[i], nullptr);
    for (std::size_t i = 0; i < jammed.size(); ++i) f[n + i] = objective.penalty(x, jammed[i], tau, weight, nullptr);
  };
  problem.jacobian = [&](std::span<const double> x, JacobianView jacobian) {
    for (std::size_t i = 0; i < n + jammed.size(); ++i) {
      for (std::size_t j = 0; j < p; ++j) jacobian(i, j) = 0.0;
      const Point& pt = i < n ? points[i] : jammed[i - n];
      std::array<double, 3> gradient{};
      if (i < n) {
        (void)objective.residual(x, pt, &gradient);
      } else {
        (void)objective.penalty(x, pt, tau, weight, &gradient);
      }
      const auto idx = indices(pt, sets);
      for (std::size_t k = 0; k < 3; ++k) jacobian(i, idx[k]) = gradient[k];
    }
  };

  // Penalty continuation: re-solve from the last solution with the weight ×10 until every
  // constraint holds to 1 % of τ (at most weight 10⁶).
  LeastSquaresResult solution = solve_least_squares(problem, linear_start(points, sets), settings.solver);
  const auto worst_violation = [&] {
    double worst = -std::numeric_limits<double>::infinity();
    for (const Point& pt : jammed) worst = std::max(worst, objective.curve(solution.x, pt).strain_rate(pt.sigma));
    return worst;
  };
  std::size_t iterations = solution.iterations;
  while (!jammed.empty() && worst_violation() > 0.01 * tau && weight < 1e6) {
    weight *= 10.0;
    solution = solve_least_squares(problem, solution.x, settings.solver);
    iterations += solution.iterations;
  }
  solution.iterations = iterations;
  if (!solution.undetermined.empty()) {
    throw std::invalid_argument("flow-curve fit: the data do not determine " + solution.undetermined +
                                " (its column of the Jacobian is degenerate: too few distinct stresses, or "
                                "all points on a branch where the other terms can absorb it)");
  }

  FlowCurveFit fit;
  fit.parameter_names = problem.parameter_names;
  fit.points = points.size();
  fit.constraint_tolerance = tau;
  for (const Point& pt : jammed) {
    const double g = objective.curve(solution.x, pt).strain_rate(pt.sigma);
    fit.constraints.push_back(FlowCurveConstraint{pt.set, pt.sigma, g, g > 0.0});
    fit.active_constraints += g > 0.0 ? 1 : 0;
  }
  fit.dof = solution.dof + fit.active_constraints;
  fit.chi2 = solution.chi2;
  fit.chi2_dof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : nan;
  fit.errors_given = weighted;
  fit.converged = solution.converged;
  fit.why = solution.why;
  fit.iterations = solution.iterations;
  const double scale = weighted ? 1.0 : fit.chi2_dof;
  fit.covariance = solution.covariance;
  for (double& v : fit.covariance) v *= scale;
  fit.correlation.assign(p * p, nan);
  for (std::size_t i = 0; i < p; ++i) {
    for (std::size_t j = 0; j < p; ++j) {
      fit.correlation[i * p + j] =
          fit.covariance[i * p + j] / std::sqrt(fit.covariance[i * p + i] * fit.covariance[j * p + j]);
    }
  }
  const auto estimate = [&](std::size_t j) {
    return Estimate{solution.x[j], std::sqrt(fit.covariance[j * p + j]), solution.at_bound[j]};
  };
  for (std::size_t d = 0; d < sets; ++d) {
    fit.sources.push_back(data[d].source);
    fit.phi.push_back(data[d].phi);
    fit.a.push_back(estimate(d));
  }
  fit.b = estimate(sets);
  fit.c = estimate(sets + 1);
  if (fit.c.value > 0.0) {
    const double b = fit.b.value, c = fit.c.value;
    const std::array<double, 2> gradient{1.0 / (6.0 * c), -b / (6.0 * c * c)};
    double variance = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
      for (std::size_t j = 0; j < 2; ++j) variance += gradient[i] * gradient[j] * fit.covariance[(sets + i) * p + sets + j];
    }
    fit.sigma_c = Estimate{model::critical_stress(b, c), std::sqrt(variance), false};
  } else {
    fit.sigma_c = Estimate{nan, nan, false};
  }

  fit.residuals.assign(sets, {});
  fit.fitted.assign(sets, {});
  for (std::size_t i = 0; i < n; ++i) {
    fit.residuals[points[i].set].push_back(solution.residuals[i] / (weighted ? 1.0 : std::sqrt(scale)));
    fit.fitted[points[i].set].push_back(objective.curve(solution.x, points[i]).strain_rate(points[i].sigma));
  }
  for (std::size_t j = 0; j < p; ++j) {
    if (!solution.at_bound[j]) continue;
    const std::string& name = problem.parameter_names[j];
    if (j == sets + 1) {
      fit.warnings.push_back("c ran to its bound 0: the data show no plastic (c sigma^2) branch, so they define no "
                             "valid model (c > 0); extend them to higher stresses");
    } else {
      fit.warnings.push_back(name + " ran to its bound 0: the data allow " + name + " between 0 and about " +
                             base::format_value(fit.covariance[j * p + j] >= 0 ? std::sqrt(fit.covariance[j * p + j]) : nan) +
                             " (one standard error)");
    }
  }
  if (weighted && fit.dof > 0 && fit.chi2_dof > 1.0 + 3.0 * std::sqrt(2.0 / static_cast<double>(fit.dof))) {
    fit.warnings.push_back("chi2/dof = " + base::format_value(fit.chi2_dof) +
                           ": the flow curve does not describe the data within their errors (or the errors are "
                           "underestimated)");
  }
  if (!weighted && fit.dof == 0) {
    fit.warnings.push_back("no errors given and no degrees of freedom left: the errors cannot be estimated");
  }
  for (const auto& k : fit.constraints) {
    if (k.g > 0.01 * tau) {  // the continuation ran out of weight before holding it to τ/100
      fit.warnings.push_back("the jammed point at sigma = " + base::format_value(k.sigma) + " is violated: g = " +
                             base::format_value(k.g) + " > tolerance/100 = " + base::format_value(0.01 * tau));
    }
  }
  if (!fit.converged) fit.warnings.push_back("the fit did not converge: " + fit.why);
  return fit;
}

}  // namespace rheochaos::fit

#include "rheochaos/fit/gamma_statistics_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/numerics/roots.hpp"
#include "rheochaos/pde/integrator.hpp"

namespace rheochaos::fit {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double failed_chi2 = 1e300;  // what Brent sees where a run failed (finite: GSL does arithmetic with it)

struct Evaluation {
  double chi2 = inf;
  analysis::SeriesStatistics model;
  std::vector<StatisticComparison> terms;
  std::string failure;  // non-empty: the model run failed
};

double combined(double a, double b, double value, double floor, double absolute_floor) {
  const double e = std::sqrt(a * a + (std::isfinite(b) ? b * b : 0.0));
  return std::max({e, floor * std::abs(value), absolute_floor});
}

// χ²(ln Γ) with every evaluation kept (the profile).
struct Objective {
  const RateSeriesData& data;
  const StressRunExperiment& experiment;
  const GammaStatisticsSettings& settings;
  const analysis::SeriesStatistics& observed;
  bool with_frequency;
  double dt;
  std::map<double, Evaluation> evaluations;

  const Evaluation& at(double x) {
    if (auto it = evaluations.find(x); it != evaluations.end()) return it->second;
    Evaluation e;
    try {
      const auto rate = stress_run_rate(experiment, std::exp(x), dt, data.gdot.size());
      e.model = analysis::series_statistics(rate, dt, settings.statistics);
    } catch (const pde::IntegrationError& error) {
      e.failure = error.what();
      return evaluations.emplace(x, std::move(e)).first->second;
    }
    const double floor = settings.relative_error_floor;
    const auto term = [&](std::string name, double d, double de, double m, double me, double absolute_floor = 0.0) {
      StatisticComparison c{std::move(name), d, de, m, std::isfinite(me) ? me : 0.0, 0.0};
      c.pull = (d - m) / combined(de, me, d, floor, absolute_floor);
      e.terms.push_back(c);
    };
    term("mean_gdot", observed.mean, observed.mean_err, e.model.mean, e.model.mean_err);
    // A standard deviation below stationary_tolerance × |mean| is a constant series to
    // round-off (analysis::analyse_spectrum): a steady run's remnant of its perturbation
    // (std ~10⁻⁹ after the transient) is no statistic to match, nor is a steady series' 0.
    term("std_gdot", observed.std, observed.std_err, e.model.std, e.model.std_err,
         settings.statistics.spectrum.stationary_tolerance * std::abs(observed.mean));
    // No peak in the model's run (steady flow, or broad-band): its frequency counts as 0, so a
    // Γ without oscillation is as far from oscillating data as their frequency is from 0.
    if (with_frequency) term("omega_peak", *observed.omega, observed.omega_err, e.model.omega.value_or(0.0), e.model.omega_err);
    e.chi2 = 0.0;
    for (const auto& c : e.terms) e.chi2 += c.pull * c.pull;
    return evaluations.emplace(x, std::move(e)).first->second;
  }
  double chi2(double x) {
    const double c = at(x).chi2;
    return std::isfinite(c) ? c : failed_chi2;
  }
};

std::string gamma_text(double x) { return base::format_value(std::exp(x)); }

}  // namespace

void RateSeriesData::validate() const {
  const std::string name = source.empty() ? std::string("rate series") : source;
  try {
    (void)analysis::make_uniform_series(t, gdot);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
}

GammaStatisticsFit fit_gamma_statistics(const RateSeriesData& data, const StressRunExperiment& experiment,
                                        const GammaStatisticsSettings& settings) {
  data.validate();
  experiment.validate();
  if (!(settings.gamma_min > 0.0 && settings.gamma_max > settings.gamma_min) || settings.scan_points < 3) {
    throw std::invalid_argument("Gamma fit: the scan needs 0 < gamma_min < gamma_max and at least 3 points (gamma_min = " +
                                base::format_value(settings.gamma_min) + ", gamma_max = " + base::format_value(settings.gamma_max) +
                                ", " + std::to_string(settings.scan_points) + " points)");
  }
  base::require_positive("tolerance", settings.tolerance);
  const double dt = (data.t.back() - data.t.front()) / static_cast<double>(data.t.size() - 1);
  GammaStatisticsFit fit;
  fit.dt = dt;
  try {
    fit.data_statistics = analysis::series_statistics(data.gdot, dt, settings.statistics);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument((data.source.empty() ? std::string("rate series") : data.source) + ": " + e.what());
  }
  const auto& observed = fit.data_statistics;
  bool with_frequency = settings.use_frequency && observed.omega.has_value();
  if (settings.use_frequency && !observed.omega) {
    fit.warnings.push_back("the data's spectrum has no peak: the frequency is left out, Gamma rests on the mean and standard deviation");
  } else if (with_frequency && !std::isfinite(observed.omega_err)) {
    with_frequency = false;
    fit.warnings.push_back("the data's largest spectral maximum, omega = " + base::format_value(*observed.omega) +
                           ", is not in every block of the series (noise, not an oscillation): the frequency is left out");
  } else if (with_frequency && observed.samples_per_period < analysis::recommended_samples_per_period) {
    fit.warnings.push_back("the data sample the dominant period 2 pi/omega = " + base::format_value(2.0 * std::numbers::pi / *observed.omega) +
                           " only " + base::format_value(observed.samples_per_period) + " times (recommended " +
                           base::format_value(analysis::recommended_samples_per_period) + "): the frequency may be aliased");
  }

  // The sampling check is about the frequency: silent where it is not used.
  if (with_frequency && observed.sampling_warning) fit.warnings.push_back("the data: " + *observed.sampling_warning);
  Objective objective{data, experiment, settings, observed, with_frequency, dt, {}};
  const double lo = std::log(settings.gamma_min), hi = std::log(settings.gamma_max);
  std::vector<double> scan;
  for (int k = 0; k < settings.scan_points; ++k) scan.push_back(lo + (hi - lo) * k / (settings.scan_points - 1));
  std::size_t best = 0;
  for (std::size_t k = 0; k < scan.size(); ++k) {
    if (objective.chi2(scan[k]) < objective.chi2(scan[best])) best = k;
  }
  double x_hat = scan[best];
  if (!std::isfinite(objective.at(x_hat).chi2)) {
    fit.why = "the model run failed at every scanned Gamma: " + objective.at(x_hat).failure;
  } else if (best == 0 || best + 1 == scan.size()) {
    fit.why = "chi2 is smallest at the end of the scan, Gamma = " + gamma_text(x_hat) + " (widen gamma_min, gamma_max)";
    fit.gamma.at_bound = true;
  } else {
    const double left = scan[best - 1], right = scan[best + 1];
    if (objective.chi2(x_hat) < objective.chi2(left) && objective.chi2(x_hat) < objective.chi2(right)) {
      try {
        (void)numerics::find_minimum([&](double x) { return objective.chi2(x); }, left, x_hat, right,
                                     numerics::Tolerance{settings.tolerance, 0.0, settings.max_iterations});
        fit.converged = true;
        fit.why = "Brent's minimum in ln Gamma to " + base::format_value(settings.tolerance);
      } catch (const std::runtime_error& e) {
        fit.why = std::string("Brent's method stopped: ") + e.what();
      }
    } else {
      fit.converged = true;  // a tie with a neighbour: chi2 is flat here at the scan's spacing
      fit.why = "the scan's minimum (chi2 flat between neighbouring scan points)";
    }
    // The best evaluated point: where chi2 is not smooth Brent's last iterate need not be it.
    for (const auto& [x, e] : objective.evaluations) {
      if (e.chi2 < objective.at(x_hat).chi2) x_hat = x;
    }
  }

  const Evaluation best_eval = objective.at(x_hat);
  fit.chi2 = best_eval.chi2;
  fit.statistics = best_eval.terms;
  fit.dof = fit.statistics.empty() ? 0 : fit.statistics.size() - 1;
  fit.chi2_dof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : GammaStatisticsFit::nan;
  fit.gamma.value = std::exp(x_hat);
  fit.gamma.error = GammaStatisticsFit::nan;

  if (std::isfinite(fit.chi2)) {
    // The profile interval: from the minimum outwards to the first evaluated point where χ²
    // exceeds χ²_min + Δ, then Brent's root on that bracket. Δ = 1, or χ²/dof where that is
    // larger (the model does not describe the data within their errors: the errors are scaled
    // by √(χ²/dof), as for a least-squares fit without data errors).
    fit.delta_chi2 = fit.dof > 0 && fit.chi2_dof > 1.0 ? fit.chi2_dof : 1.0;
    const double target = fit.chi2 + fit.delta_chi2;
    const auto rise = [&](double x) { return objective.chi2(x) - target; };
    double lo_x = GammaStatisticsFit::nan, hi_x = GammaStatisticsFit::nan;
    const std::string delta_text = fit.delta_chi2 > 1.0 ? "chi2/dof = " + base::format_value(fit.delta_chi2) : "1";
    for (const int side : {-1, 1}) {
      std::vector<double> xs;
      for (const auto& [x, e] : objective.evaluations) xs.push_back(x);
      if (side < 0) std::reverse(xs.begin(), xs.end());
      auto it = std::next(std::find(xs.begin(), xs.end(), x_hat));
      double inner = x_hat;
      std::optional<double> outer;
      for (; it != xs.end(); ++it) {
        if (rise(*it) > 0.0) {
          outer = *it;
          break;
        }
        inner = *it;
      }
      if (!outer) {
        fit.warnings.push_back("chi2 does not rise by " + delta_text + (side < 0 ? " below" : " above") +
                               " Gamma within the scan: no " + (side < 0 ? "lower" : "upper") + " end of the interval");
        continue;
      }
      // To 1 % of the inner end's distance from the minimum (the root is farther): χ² carries
      // the runs' sampling noise (~0.01 near the ends in the round trip), which a tighter root
      // chases without gain.
      const double accuracy = std::max(settings.tolerance, 0.01 * std::abs(inner - x_hat));
      double root = numerics::find_root(rise, std::min(inner, *outer), std::max(inner, *outer),
                                        numerics::Tolerance{accuracy, 0.0, 60});
      // A rugged χ² (chaotic runs, or a model at the edge of a regime) can fall below the
      // target again farther out: the set below it is then no interval, and its outermost
      // evaluated point is the end.
      std::vector<double> all;
      for (const auto& [x, e] : objective.evaluations) all.push_back(x);
      for (double x : all) {
        if ((x - root) * side > 0.0 && rise(x) <= 0.0) {
          root = x;
          fit.rugged = true;
        }
      }
      (side < 0 ? lo_x : hi_x) = root;
    }
    // Rugged on a fine scale too: between the best scan point's neighbours an evaluation that is
    // a local extremum by more than Δ/2 against both of its neighbouring evaluations (a chaotic
    // run's trajectory, and so its statistics, change with any change of Γ: Brent converges
    // onto a spike, and the first crossing is no error). A smooth χ² has one extremum there,
    // its minimum, whose neighbours Brent leaves within its tolerance, well inside Δ/2. (With
    // "by more than Δ" a spike whose nearest evaluations were the interval's roots, at exactly
    // χ²_min + Δ, passed: 2 of 200 chaotic round trips reported Γ to 4·10⁻⁴ relative.)
    const bool interior = best > 0 && best + 1 < scan.size();
    if (interior) {
      std::vector<double> cs;
      for (const auto& [x, e] : objective.evaluations) {
        if (x >= scan[best - 1] && x <= scan[best + 1]) cs.push_back(objective.chi2(x));
      }
      for (std::size_t k = 1; k + 1 < cs.size(); ++k) {
        const double up = std::min(cs[k] - cs[k - 1], cs[k] - cs[k + 1]);
        const double down = std::min(cs[k - 1] - cs[k], cs[k + 1] - cs[k]);
        if (up > 0.5 * fit.delta_chi2 || down > 0.5 * fit.delta_chi2) fit.rugged = true;
      }
    }
    bool smoothed = false;
    if (fit.rugged && interior && settings.rugged_points >= 3) {
      // χ² as trend plus noise: a least-squares parabola in ln Γ over the best scan point's
      // neighbours, from rugged_points more evaluations spread evenly there and every earlier
      // one inside; its vertex is Γ, its curvature a the interval ±√(Δ/a).
      const double left = scan[best - 1], right = scan[best + 1], mid = 0.5 * (left + right);
      for (int k = 0; k < settings.rugged_points; ++k) {
        (void)objective.chi2(left + (right - left) * (k + 0.5) / settings.rugged_points);
      }
      std::vector<double> us, ys;
      for (const auto& [x, e] : objective.evaluations) {
        if (x >= left && x <= right && std::isfinite(e.chi2)) us.push_back(x - mid), ys.push_back(e.chi2);
      }
      const auto n = static_cast<Eigen::Index>(us.size());
      Eigen::MatrixXd a_matrix(n, 3);
      Eigen::VectorXd y(n);
      for (Eigen::Index i = 0; i < n; ++i) {
        const double u = us[static_cast<std::size_t>(i)];
        a_matrix(i, 0) = 1.0, a_matrix(i, 1) = u, a_matrix(i, 2) = u * u;
        y(i) = ys[static_cast<std::size_t>(i)];
      }
      const Eigen::Vector3d c = a_matrix.colPivHouseholderQr().solve(y);
      const double vertex = mid - c(1) / (2.0 * c(2));
      if (c(2) > 0.0 && vertex > left && vertex < right) {
        smoothed = true;
        const double minimum = c(0) - c(1) * c(1) / (4.0 * c(2));
        const double dof = static_cast<double>(std::max<std::size_t>(fit.dof, 1));
        fit.delta_chi2 = std::max(1.0, minimum / dof);
        const double half = std::sqrt(fit.delta_chi2 / c(2));
        x_hat = vertex;
        lo_x = vertex - half;
        hi_x = vertex + half;
        const Evaluation& at_vertex = objective.at(x_hat);
        fit.chi2 = at_vertex.chi2;
        fit.statistics = at_vertex.terms;
        fit.chi2_dof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : GammaStatisticsFit::nan;
        fit.gamma.value = std::exp(x_hat);
        if (fit.converged) fit.why = "the vertex of a parabola fitted to a rugged chi2 over the best scan interval";
        fit.warnings.push_back("chi2 is rugged (a chaotic run's statistics change with any change of Gamma): Gamma and its interval are "
                               "from a parabola fitted to chi2 at " + std::to_string(us.size()) + " evaluations over [" +
                               gamma_text(left) + ", " + gamma_text(right) + "], minimum " + base::format_value(minimum) +
                               ", interval at chi2 + " + base::format_value(fit.delta_chi2));
      }
    }
    if (fit.rugged && !smoothed && interior) {
      // No parabola with its vertex inside the best scan interval (χ²'s trend there is flat or
      // concave under its noise): the evaluations' interval may be a spike's, orders of
      // magnitude too narrow (9 of 200 chaotic round trips: errors 10⁻⁹–10⁻⁶ relative, pulls
      // up to 3·10⁵). Γ is known only to the scan's spacing: its neighbours bound it.
      lo_x = std::min(lo_x, scan[best - 1]);
      hi_x = std::max(hi_x, scan[best + 1]);
      if (!std::isfinite(lo_x)) lo_x = scan[best - 1];
      if (!std::isfinite(hi_x)) hi_x = scan[best + 1];
      fit.warnings.push_back("chi2 is rugged and no parabola fits the best scan interval: Gamma is known only to the scan's "
                             "spacing, and the interval spans the best scan point's neighbours [" + gamma_text(scan[best - 1]) +
                             ", " + gamma_text(scan[best + 1]) + "] (or farther evaluations below chi2_min + " + delta_text + ")");
    } else if (fit.rugged && !smoothed) {
      fit.warnings.push_back("chi2 is rugged: it falls below chi2_min + " + delta_text +
                             " again away from the minimum, or jumps between close evaluations; the interval spans the outermost "
                             "evaluation below it (no parabola fits the best scan interval)");
    }
    fit.smoothed = smoothed;
    if (std::isfinite(lo_x)) fit.profile_lo = std::exp(lo_x);
    if (std::isfinite(hi_x)) fit.profile_hi = std::exp(hi_x);
    if (std::isfinite(lo_x) && std::isfinite(hi_x)) {
      fit.gamma.error = fit.gamma.value * 0.5 * (hi_x - lo_x);
    } else if (std::isfinite(lo_x) || std::isfinite(hi_x)) {
      fit.gamma.error = fit.gamma.value * std::abs((std::isfinite(lo_x) ? lo_x : hi_x) - x_hat);
    }
    double scan_max = -inf;
    for (double x : scan) scan_max = std::max(scan_max, objective.chi2(x));
    if (scan_max - fit.chi2 < fit.delta_chi2) {  // a minimum of a flat χ² is noise, not a fit
      fit.converged = false;
      fit.why = "the statistics do not determine Gamma: chi2 changes by less than " + delta_text + " over the whole scan";
    }
    fit.model_gdot = stress_run_rate(experiment, fit.gamma.value, dt, data.gdot.size());
  }
  for (const auto& [x, e] : objective.evaluations) {
    fit.profile.push_back({std::exp(x), e.chi2});
    if (!e.failure.empty()) fit.warnings.push_back("the model run failed at Gamma = " + gamma_text(x) + ": " + e.failure);
  }
  fit.integrations = objective.evaluations.size() + (fit.model_gdot.empty() ? 0 : 1);
  if (fit.gamma.at_bound) {
    fit.warnings.push_back("Gamma = " + base::format_value(fit.gamma.value) + " is at the end of the scanned range [" +
                           base::format_value(settings.gamma_min) + ", " + base::format_value(settings.gamma_max) + "]");
  }
  if (fit.dof > 0 && std::isfinite(fit.chi2_dof) && fit.chi2_dof > 1.0 + 3.0 * std::sqrt(2.0 / static_cast<double>(fit.dof))) {
    fit.warnings.push_back("chi2/dof = " + base::format_value(fit.chi2_dof) +
                           ": the model's statistics do not describe the data's within their errors");
  }
  if (!fit.converged) fit.warnings.push_back("the Gamma fit did not converge: " + fit.why);
  return fit;
}

}  // namespace rheochaos::fit

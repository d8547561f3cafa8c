#include "rheochaos/fit/gamma_profile.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/numerics/roots.hpp"

namespace rheochaos::fit {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double failed_chi2 = 1e300;  // what GSL sees where χ² is infinite (it does arithmetic with it)

std::string gamma_text(double x) { return base::format_value(std::exp(x)); }

// Every evaluation kept, each point evaluated once.
struct Memo {
  const std::function<double(double)>& f;
  std::map<double, double>& values;
  double operator()(double x) {
    if (auto it = values.find(x); it != values.end()) return it->second;
    const double c = f(x);
    return values.emplace(x, std::isnan(c) ? inf : c).first->second;
  }
  double finite(double x) {
    const double c = (*this)(x);
    return std::isfinite(c) ? c : failed_chi2;
  }
};

struct Parabola {
  double vertex, minimum, curvature;
  std::size_t points;
};

// rugged_points more evaluations spread evenly over [l, r], then the least-squares parabola
// through every evaluation there; nullopt: concave, or its vertex outside [l, r].
std::optional<Parabola> parabola_over(Memo& chi2, double l, double r, int added) {
  for (int k = 0; k < added; ++k) (void)chi2(l + (r - l) * (k + 0.5) / added);
  const double mid = 0.5 * (l + r);
  std::vector<double> us, ys;
  for (const auto& [x, c] : chi2.values) {
    if (x >= l && x <= r && std::isfinite(c)) us.push_back(x - mid), ys.push_back(c);
  }
  if (us.size() < 3) return std::nullopt;
  const auto n = static_cast<Eigen::Index>(us.size());
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = us[static_cast<std::size_t>(i)];
    a(i, 0) = 1.0, a(i, 1) = u, a(i, 2) = u * u;
    y(i) = ys[static_cast<std::size_t>(i)];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(y);
  const double vertex = mid - c(1) / (2.0 * c(2));
  if (!(c(2) > 0.0 && vertex > l && vertex < r)) return std::nullopt;
  return Parabola{vertex, c(0) - c(1) * c(1) / (4.0 * c(2)), c(2), us.size()};
}

}  // namespace

void GammaProfileSettings::validate() const {
  if (!(gamma_min > 0.0 && gamma_max > gamma_min) || scan_points < 3) {
    throw std::invalid_argument("Gamma fit: the scan needs 0 < gamma_min < gamma_max and at least 3 points (gamma_min = " +
                                base::format_value(gamma_min) + ", gamma_max = " + base::format_value(gamma_max) + ", " +
                                std::to_string(scan_points) + " points)");
  }
  base::require_positive("tolerance", tolerance);
  base::require_positive("zoom width", zoom_width);
}

GammaProfile minimise_gamma_profile(const std::function<double(double)>& function, std::size_t dof,
                                    const GammaProfileSettings& settings) {
  settings.validate();
  GammaProfile fit;
  Memo chi2{function, fit.evaluations};
  const double lo = std::log(settings.gamma_min), hi = std::log(settings.gamma_max);
  std::vector<double> scan;
  for (int k = 0; k < settings.scan_points; ++k) scan.push_back(lo + (hi - lo) * k / (settings.scan_points - 1));
  std::size_t best = 0;
  for (std::size_t k = 0; k < scan.size(); ++k) {
    if (chi2.finite(scan[k]) < chi2.finite(scan[best])) best = k;
  }
  double x_hat = scan[best];
  if (!std::isfinite(chi2(x_hat))) {
    fit.failed = true;
    fit.why = "chi2 could not be evaluated at any scanned Gamma";
  } else if (best == 0 || best + 1 == scan.size()) {
    fit.why = "chi2 is smallest at the end of the scan, Gamma = " + gamma_text(x_hat) + " (widen gamma_min, gamma_max)";
    fit.at_bound = true;
  } else {
    const double left = scan[best - 1], right = scan[best + 1];
    if (chi2.finite(x_hat) < chi2.finite(left) && chi2.finite(x_hat) < chi2.finite(right)) {
      try {
        (void)numerics::find_minimum([&](double x) { return chi2.finite(x); }, left, x_hat, right,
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
    for (const auto& [x, c] : fit.evaluations) {
      if (c < chi2(x_hat)) x_hat = x;
    }
  }
  fit.x = x_hat;
  fit.chi2 = chi2(x_hat);
  if (!std::isfinite(fit.chi2)) return fit;

  const double dof_value = static_cast<double>(dof);
  fit.delta_chi2 = dof > 0 && fit.chi2 / dof_value > 1.0 ? fit.chi2 / dof_value : 1.0;
  const double target = fit.chi2 + fit.delta_chi2;
  const auto rise = [&](double x) { return chi2.finite(x) - target; };
  double lo_x = GammaProfile::nan, hi_x = GammaProfile::nan;
  const std::string delta_text = fit.delta_chi2 > 1.0 ? "chi2/dof = " + base::format_value(fit.delta_chi2) : "1";
  const auto evaluated = [&] {
    std::vector<double> xs;
    for (const auto& [x, c] : fit.evaluations) xs.push_back(x);
    return xs;
  };
  for (const int side : {-1, 1}) {
    std::vector<double> xs = evaluated();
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
    // To 1 % of the inner end's distance from the minimum (the root is farther): χ² carries the
    // runs' sampling noise (~0.01 near the ends in the periodic round trip), which a tighter
    // root chases without gain.
    const double accuracy = std::max(settings.tolerance, 0.01 * std::abs(inner - x_hat));
    double root = numerics::find_root(rise, std::min(inner, *outer), std::max(inner, *outer),
                                      numerics::Tolerance{accuracy, 0.0, 60});
    // A rugged χ² can fall below the target again farther out: the set below it is then no
    // interval, and its outermost evaluated point is the end.
    for (double x : evaluated()) {
      if ((x - root) * side > 0.0 && rise(x) <= 0.0) {
        root = x;
        fit.rugged = true;
      }
    }
    (side < 0 ? lo_x : hi_x) = root;
  }
  // Rugged on a fine scale too. A smooth χ² has one extremum between the best scan point's
  // neighbours, its minimum, whose neighbours Brent leaves within its tolerance, well inside
  // Δ/2. (With "by more than Δ" a spike whose nearest evaluations were the interval's roots, at
  // exactly χ²_min + Δ, passed: 2 of 200 chaotic round trips reported Γ to 4·10⁻⁴ relative.)
  const bool interior = best > 0 && best + 1 < scan.size();
  if (interior) {
    std::vector<double> cs;
    for (const auto& [x, c] : fit.evaluations) {
      if (x >= scan[best - 1] && x <= scan[best + 1]) cs.push_back(chi2.finite(x));
    }
    for (std::size_t k = 1; k + 1 < cs.size(); ++k) {
      const double up = std::min(cs[k] - cs[k - 1], cs[k] - cs[k + 1]);
      const double down = std::min(cs[k - 1] - cs[k], cs[k + 1] - cs[k]);
      if (up > 0.5 * fit.delta_chi2 || down > 0.5 * fit.delta_chi2) fit.rugged = true;
    }
  }
  if (fit.rugged && interior && settings.rugged_points >= 3) {
    const double dof_or_one = std::max(dof_value, 1.0);
    const auto half_width = [&](const Parabola& q) { return std::sqrt(std::max(1.0, q.minimum / dof_or_one) / q.curvature); };
    double left = scan[best - 1], right = scan[best + 1];
    std::optional<Parabola> q = parabola_over(chi2, left, right, settings.rugged_points);
    // χ² is a parabola only near its minimum: where the interval is much narrower than the
    // bracket, the far points' rise (not quadratic in ln Γ) pulls the vertex — by 2.6 ± 0.5 % of
    // Γ over 20 chaotic round trips with correlated statistics, whose errors are 2 %. So zoom in:
    // parabolas over brackets about the last vertex, each at most half as wide as the one before
    // (a bias of the vertex larger than the half-width would leave a narrower bracket without the
    // minimum), down to ± zoom_width half-widths.
    for (int zoom = 0; q && zoom < 8; ++zoom) {
      const double width = right - left;
      const double half = std::max(settings.zoom_width * half_width(*q), 0.25 * width);
      if (2.0 * half > 0.75 * width) break;
      const double l = std::max(left, q->vertex - half), r = std::min(right, q->vertex + half);
      const std::optional<Parabola> narrower = parabola_over(chi2, l, r, settings.rugged_points);
      if (!narrower) break;
      q = narrower, left = l, right = r;
    }
    if (q) {
      fit.smoothed = true;
      fit.parabola_lo = left, fit.parabola_hi = right;
      fit.delta_chi2 = std::max(1.0, q->minimum / dof_or_one);
      const double half = half_width(*q);
      x_hat = q->vertex;
      lo_x = q->vertex - half;
      hi_x = q->vertex + half;
      fit.x = x_hat;
      fit.chi2 = chi2(x_hat);
      if (fit.converged) fit.why = "the vertex of a parabola fitted to a rugged chi2 over the best scan interval";
      fit.warnings.push_back("chi2 is rugged (a chaotic run's statistics change with any change of Gamma): Gamma and its interval are "
                             "from a parabola fitted to chi2 at " + std::to_string(q->points) + " evaluations over [" +
                             gamma_text(left) + ", " + gamma_text(right) + "], minimum " + base::format_value(q->minimum) +
                             ", interval at chi2 + " + base::format_value(fit.delta_chi2));
    }
  }
  if (fit.rugged && !fit.smoothed && interior) {
    // No parabola with its vertex inside the best scan interval (χ²'s trend there is flat or
    // concave under its noise): the evaluations' interval may be a spike's, orders of magnitude
    // too narrow (9 of 200 chaotic round trips: errors 10⁻⁹–10⁻⁶ relative, pulls up to 3·10⁵).
    // Γ is known only to the scan's spacing: its neighbours bound it.
    lo_x = std::isfinite(lo_x) ? std::min(lo_x, scan[best - 1]) : scan[best - 1];
    hi_x = std::isfinite(hi_x) ? std::max(hi_x, scan[best + 1]) : scan[best + 1];
    fit.warnings.push_back("chi2 is rugged and no parabola fits the best scan interval: Gamma is known only to the scan's "
                           "spacing, and the interval spans the best scan point's neighbours [" + gamma_text(scan[best - 1]) +
                           ", " + gamma_text(scan[best + 1]) + "] (or farther evaluations below chi2_min + " + delta_text + ")");
  } else if (fit.rugged && !fit.smoothed) {
    fit.warnings.push_back("chi2 is rugged: it falls below chi2_min + " + delta_text +
                           " again away from the minimum, or jumps between close evaluations; the interval spans the outermost "
                           "evaluation below it (no parabola fits the best scan interval)");
  }
  fit.lo = lo_x;
  fit.hi = hi_x;
  double scan_max = -inf;
  for (double x : scan) scan_max = std::max(scan_max, chi2.finite(x));
  if (scan_max - fit.chi2 < fit.delta_chi2) {  // a minimum of a flat χ² is noise, not a fit
    fit.converged = false;
    fit.why = "the statistics do not determine Gamma: chi2 changes by less than " + delta_text + " over the whole scan";
  }
  return fit;
}

}  // namespace rheochaos::fit

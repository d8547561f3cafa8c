#pragma once
// The minimum of a χ² profile in x = ln Γ and its interval, for an objective that may be rugged
// — the numerics of the simulation-based Γ fit (fit_gamma_statistics), apart from its model runs
// so that they can be tested on constructed profiles.
//
// A logarithmic scan, then Brent's method (GSL, numerics::find_minimum) between the best scan
// point's neighbours. The interval is where χ² rises by Δ = 1 from its minimum — by Δ = χ²/dof
// where that exceeds 1 (errors scaled by √(χ²/dof), as for a least-squares fit without data
// errors) — found by Brent's root from the minimum outwards, and extended to the outermost
// evaluation below χ²_min + Δ where χ² falls below it again (rugged). Where χ² is rugged on a fine
// scale — between the best scan point's neighbours an evaluation that is an extremum by more
// than Δ/2 against both of its neighbouring evaluations (a chaotic run's statistics change with
// any change of Γ: χ² is a trend plus O(1) noise, and Brent lands on a spike) — Γ and the
// interval come from a least-squares parabola in ln Γ over that bracket (rugged_points more
// evaluations), then from parabolas over brackets about the last vertex, each at most half the
// last one, down to ± zoom_width half-widths. Without a convex parabola whose vertex lies inside, the interval spans the
// best scan point's neighbours: Γ is known only to the scan's spacing.
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace rheochaos::fit {

struct GammaProfileSettings {
  double gamma_min = 1e-4, gamma_max = 1.0;  // the scanned range (Γ is not sought outside it)
  int scan_points = 13;                      // logarithmically spaced, ≥ 3
  double tolerance = 1e-5;                   // of Brent's minimum and the interval's ends, in ln Γ
  int rugged_points = 12;                    // evaluations added for each parabola (< 3: none)
  double zoom_width = 4.0;                   // later parabolas span ± this × the last half-width
  int max_iterations = 40;
  // Throws std::invalid_argument naming the value: not 0 < gamma_min < gamma_max, fewer than 3
  // scan points, a tolerance or zoom width ≤ 0.
  void validate() const;
};

struct GammaProfile {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double x = nan;                 // ln Γ at the minimum
  double chi2 = nan;              // χ² evaluated there
  double lo = nan, hi = nan;      // the interval's ends in ln Γ (NaN: not within the scan)
  double delta_chi2 = 1.0;        // the rise that defines it
  bool at_bound = false;          // the scan's smallest χ² is at an end of the scan
  bool failed = false;            // χ² was infinite at every scanned point
  bool rugged = false, smoothed = false;
  double parabola_lo = nan, parabola_hi = nan;  // smoothed: the last parabola's bracket in ln Γ
  bool converged = false;         // false: at a bound, failed, or χ² does not determine Γ
  std::string why;
  std::vector<std::string> warnings;
  std::map<double, double> evaluations;  // every ln Γ evaluated → χ² (+inf where it failed)
};

// chi2(ln Γ): +inf where it cannot be evaluated. dof: the χ²'s degrees of freedom (for
// Δ = χ²/dof; 0: Δ = 1). Throws std::invalid_argument for bad settings (validate).
[[nodiscard]] GammaProfile minimise_gamma_profile(const std::function<double(double)>& chi2, std::size_t dof,
                                                  const GammaProfileSettings& settings = {});

}  // namespace rheochaos::fit

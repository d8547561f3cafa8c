#include "rheochaos/fit/gamma_statistics_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "rheochaos/analysis/uniform_series.hpp"
#include "rheochaos/base/validation.hpp"
#include "rheochaos/fit/statistics_chi2.hpp"
#include "rheochaos/pde/integrator.hpp"

namespace rheochaos::fit {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// " in the band [a, b]" for the warnings; empty for the whole spectrum.
std::string frequency_band(const analysis::SeriesStatisticsSettings& statistics) {
  if (statistics.omega_min <= 0.0 && statistics.omega_max <= 0.0) return {};
  return " in the band omega = [" + base::format_value(statistics.omega_min) + ", " +
         (statistics.omega_max > 0.0 ? base::format_value(statistics.omega_max) : std::string("Nyquist")) + "]";
}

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

// χ²(ln Γ) with every evaluation kept (the profile). Each run enters with its own errors: the
// model's finite-time noise adds var_m(Γ)/e² to the expected χ², and e² ⊃ var_m's estimate
// compensates it. Holding the model errors at the best scan point's values instead (tried
// 2026-12-24) moved Γ 4.2 ± 0.3 % low over 94 chaotic round trips, towards the Γ whose runs are
// least noisy.
struct Objective {
  const RateSeriesData& data;
  const StressRunExperiment& experiment;
  const GammaStatisticsSettings& settings;
  const analysis::SeriesStatistics& observed;
  FrequencyStatistic frequency;  // none where the data do not have the chosen one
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
    std::vector<StatisticDifference> differences;
    const auto term = [&](std::string name, double d, double de, double m, double me, std::span<const double> data_blocks,
                          std::span<const double> model_blocks, double absolute_floor = 0.0) {
      StatisticComparison c{std::move(name), d, de, m, std::isfinite(me) ? me : 0.0, 0.0};
      c.pull = (d - m) / combined(de, me, d, floor, absolute_floor);
      e.terms.push_back(c);
      differences.push_back({c.pull, data_blocks, model_blocks});
    };
    term("mean_gdot", observed.mean, observed.mean_err, e.model.mean, e.model.mean_err, observed.block_mean, e.model.block_mean);
    // A standard deviation below stationary_tolerance × |mean| is a constant series to
    // round-off (analysis::analyse_spectrum): a steady run's remnant of its perturbation
    // (std ~10⁻⁹ after the transient) is no statistic to match, nor is a steady series' 0.
    term("std_gdot", observed.std, observed.std_err, e.model.std, e.model.std_err, observed.block_std, e.model.block_std,
         settings.statistics.spectrum.stationary_tolerance * std::abs(observed.mean));
    // No peak in the model's run (steady flow, or broad-band), or no centroid (steady flow): its
    // frequency counts as 0, so a Γ without oscillation is as far from oscillating data as
    // their frequency is from 0.
    if (frequency == FrequencyStatistic::peak) {
      term("omega_peak", *observed.omega, observed.omega_err, e.model.omega.value_or(0.0), e.model.omega_err, {}, {});
    } else if (frequency == FrequencyStatistic::centroid) {
      term("omega_centroid", observed.omega_centroid, observed.omega_centroid_err,
           std::isfinite(e.model.omega_centroid) ? e.model.omega_centroid : 0.0, e.model.omega_centroid_err,
           observed.block_centroid, e.model.block_centroid);
    }
    e.chi2 = statistics_chi2(differences, settings.correlated);
    return evaluations.emplace(x, std::move(e)).first->second;
  }
};

// κ, the mean of e_model²/e_data² over the statistics and the runs in [lo, hi] in ln Γ, and the
// number of those runs.
std::pair<double, std::size_t> model_variance_ratio(const Objective& objective, double lo, double hi) {
  double sum = 0.0;
  std::size_t terms = 0, runs = 0;
  for (const auto& [x, e] : objective.evaluations) {
    if (x < lo || x > hi || !std::isfinite(e.chi2)) continue;
    ++runs;
    for (const auto& c : e.terms) {
      if (c.data_err > 0.0 && std::isfinite(c.data_err) && std::isfinite(c.model_err)) {
        sum += (c.model_err * c.model_err) / (c.data_err * c.data_err);
        ++terms;
      }
    }
  }
  return {terms > 0 ? sum / static_cast<double>(terms) : std::numeric_limits<double>::quiet_NaN(), runs};
}

}  // namespace

std::string_view to_string(FrequencyStatistic frequency) {
  switch (frequency) {
    case FrequencyStatistic::none: return "none";
    case FrequencyStatistic::peak: return "peak";
    case FrequencyStatistic::centroid: return "centroid";
  }
  return "?";
}

FrequencyStatistic frequency_statistic_from_name(std::string_view name) {
  for (const auto f : {FrequencyStatistic::none, FrequencyStatistic::peak, FrequencyStatistic::centroid}) {
    if (name == to_string(f)) return f;
  }
  throw std::invalid_argument("frequency statistic '" + std::string(name) + "' is not one of none, peak, centroid");
}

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
  settings.GammaProfileSettings::validate();
  const double dt = (data.t.back() - data.t.front()) / static_cast<double>(data.t.size() - 1);
  GammaStatisticsFit fit;
  fit.dt = dt;
  try {
    fit.data_statistics = analysis::series_statistics(data.gdot, dt, settings.statistics);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument((data.source.empty() ? std::string("rate series") : data.source) + ": " + e.what());
  }
  const auto& observed = fit.data_statistics;
  fit.omega_min = settings.statistics.omega_min;
  fit.omega_max = settings.statistics.omega_max;
  const std::string band = frequency_band(settings.statistics);
  FrequencyStatistic frequency = settings.frequency;
  if (frequency == FrequencyStatistic::peak) {
    if (!observed.omega) {
      frequency = FrequencyStatistic::none;
      fit.warnings.push_back("the data's spectrum has no peak" + band + ": the frequency is left out, Gamma rests on the mean and standard deviation");
    } else if (!std::isfinite(observed.omega_err)) {
      frequency = FrequencyStatistic::none;
      fit.warnings.push_back("the data's largest spectral maximum, omega = " + base::format_value(*observed.omega) +
                             ", is not in every block of the series (noise, not an oscillation): the frequency is left out");
    } else if (observed.samples_per_period < analysis::recommended_samples_per_period) {
      fit.warnings.push_back("the data sample the dominant period 2 pi/omega = " + base::format_value(2.0 * std::numbers::pi / *observed.omega) +
                             " only " + base::format_value(observed.samples_per_period) + " times (recommended " +
                             base::format_value(analysis::recommended_samples_per_period) + "): the frequency may be aliased");
    }
  } else if (frequency == FrequencyStatistic::centroid && !std::isfinite(observed.omega_centroid_err)) {
    frequency = FrequencyStatistic::none;
    fit.warnings.push_back("the data's series (or one of its spectral blocks) is constant to round-off" +
                           (band.empty() ? std::string() : " or has no power" + band) +
                           ": the spectral centroid is left out, Gamma rests on the mean and standard deviation");
  }

  // The sampling check is about the frequency: silent where it is not used.
  if (frequency != FrequencyStatistic::none && observed.sampling_warning) fit.warnings.push_back("the data: " + *observed.sampling_warning);
  Objective objective{data, experiment, settings, observed, frequency, dt, {}};
  const std::size_t dof = frequency == FrequencyStatistic::none ? 1 : 2;  // statistics − 1
  const GammaProfile profile = minimise_gamma_profile([&](double x) { return objective.at(x).chi2; }, dof, settings);
  fit.converged = profile.converged;
  fit.why = profile.why;
  if (profile.failed) fit.why = "the model run failed at every scanned Gamma: " + objective.at(profile.x).failure;
  fit.gamma.at_bound = profile.at_bound;
  fit.rugged = profile.rugged;
  fit.smoothed = profile.smoothed;
  fit.delta_chi2 = profile.delta_chi2;
  fit.warnings.insert(fit.warnings.end(), profile.warnings.begin(), profile.warnings.end());
  const Evaluation& best = objective.at(profile.x);
  fit.chi2 = best.chi2;
  fit.statistics = best.terms;
  fit.dof = fit.statistics.empty() ? 0 : fit.statistics.size() - 1;
  fit.chi2_dof = fit.dof > 0 ? fit.chi2 / static_cast<double>(fit.dof) : GammaStatisticsFit::nan;
  fit.gamma.value = std::exp(profile.x);
  fit.gamma.error = GammaStatisticsFit::nan;
  if (std::isfinite(fit.chi2)) {
    double lo = profile.lo, hi = profile.hi;
    if (profile.smoothed) {
      // The parabola averages the model runs' noise over its evaluations (a chaotic run's
      // statistics are a new realisation at every Γ), but χ²'s errors include the model's
      // variance, which makes its curvature (1 + κ) times too small for the data's noise alone,
      // κ = e_model²/e_data². The vertex's variance is the data's, 1/(1 + κ) of the interval's,
      // plus the model's averaged over the N evaluations: the interval narrows by
      // √((1 + κ/N)/(1 + κ)). (Without it, 89 chaotic round trips had pulls of width 0.66.)
      const auto [kappa, n] = model_variance_ratio(objective, profile.parabola_lo, profile.parabola_hi);
      if (std::isfinite(kappa) && n > 0) {
        fit.model_variance_ratio = kappa;
        const double narrowing = std::sqrt((1.0 + kappa / static_cast<double>(n)) / (1.0 + kappa));
        fit.interval_narrowing = narrowing;
        lo = profile.x - (profile.x - lo) * narrowing;
        hi = profile.x + (hi - profile.x) * narrowing;
      }
    }
    if (std::isfinite(lo)) fit.profile_lo = std::exp(lo);
    if (std::isfinite(hi)) fit.profile_hi = std::exp(hi);
    if (std::isfinite(lo) && std::isfinite(hi)) {
      fit.gamma.error = fit.gamma.value * 0.5 * (hi - lo);
    } else if (std::isfinite(lo) || std::isfinite(hi)) {
      fit.gamma.error = fit.gamma.value * std::abs((std::isfinite(lo) ? lo : hi) - profile.x);
    }
    fit.model_gdot = stress_run_rate(experiment, fit.gamma.value, dt, data.gdot.size());
  }
  for (const auto& [x, e] : objective.evaluations) {
    fit.profile.push_back({std::exp(x), e.chi2});
    if (!e.failure.empty()) fit.warnings.push_back("the model run failed at Gamma = " + base::format_value(std::exp(x)) + ": " + e.failure);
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

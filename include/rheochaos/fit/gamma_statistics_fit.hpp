#pragma once
// Γ from the statistics of a stress-controlled run: the mean and standard deviation of the mean
// strain rate and the dominant angular frequency of its spectrum (analysis::series_statistics,
// batch-means errors), compared with the same statistics of model runs (fit::stress_run_rate)
// sampled exactly as the data are (same Δt, same number of samples, same blocks and spectral
// estimate, so the estimators' biases cancel):
//     z_k = (s_k^data − s_k^model(Γ)) / √(e_k,data² + e_k,model²),   χ²(Γ) = statistics_chi2(z):
// zᵀ R⁻¹ z with R the statistics' correlation from the data's and the run's blocks, corrected for
// being estimated (statistics_chi2.hpp); with `correlated` false, χ² = Σ z_k².
// Γ enters the model only through t = Γt′, y = √Γ y′, so at fixed L the statistics depend on
// ℓ = L/√Γ and frequencies scale as f(ℓ)/Γ: the frequency is what determines Γ best. Each
// model run is deterministic (the experiment's perturbation has a fixed seed), but where the
// model is chaotic χ²(Γ) is not smooth, so the minimisation is derivative-free and tolerates a
// rugged χ²: minimise_gamma_profile (gamma_profile.hpp: a logarithmic scan, Brent's method, the
// interval where χ² rises by Δ = max(1, χ²/dof), parabolas over a rugged χ²). The scan and every
// later evaluation are returned as the profile.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "rheochaos/analysis/series_statistics.hpp"
#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/fit/gamma_profile.hpp"
#include "rheochaos/fit/stress_run.hpp"

namespace rheochaos::fit {

struct RateSeriesData {
  std::vector<double> t;     // uniformly spaced, increasing
  std::vector<double> gdot;  // mean strain rate
  std::string source;
  // Throws std::invalid_argument naming the source, row and value: sizes that differ, a NaN or
  // infinite t or rate, times that do not increase or are not uniformly spaced.
  void validate() const;
};

// Which frequency of the spectrum enters χ² besides the mean and the standard deviation.
enum class FrequencyStatistic {
  none,
  peak,      // the largest peak (omega_peak): sharp for periodic runs, but in chaos a discrete
             // statistic that jumps between spectral maxima (the heavy tail of the pulls)
  centroid,  // the spectral centroid (omega_centroid): continuous in the spectrum
};
[[nodiscard]] std::string_view to_string(FrequencyStatistic frequency);
// Inverse of to_string; throws std::invalid_argument naming the value and the choices.
[[nodiscard]] FrequencyStatistic frequency_statistic_from_name(std::string_view name);

// The scan, Brent's method and the rugged-χ² treatment: GammaProfileSettings (gamma_profile.hpp).
struct GammaStatisticsSettings : GammaProfileSettings {
  FrequencyStatistic frequency = FrequencyStatistic::peak;  // used where the data have it
  // χ² with the statistics' joint batch-means correlation (mean, std and centroid from the same
  // blocks; the peak's own blocks are taken as independent of them). false: as independent.
  bool correlated = true;
  analysis::SeriesStatisticsSettings statistics;
  // Relative error floor of every statistic (the integrations' accuracy): an exactly periodic
  // series can have block errors of zero.
  double relative_error_floor = 1e-6;
};

// One statistic at the fitted Γ.
struct StatisticComparison {
  std::string name;  // "mean_gdot", "std_gdot", "omega_peak" or "omega_centroid"
  double data = 0.0, data_err = 0.0, model = 0.0, model_err = 0.0;
  double pull = 0.0;  // (data − model)/√(data_err² + model_err²)
};

struct ProfilePoint {
  double gamma = 0.0;
  double chi2 = 0.0;  // +inf where the model run failed
};

struct GammaStatisticsFit {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  Estimate gamma;             // error: half the profile interval's width in ln Γ, times Γ
  double profile_lo = nan;    // where χ² = χ²_min + Δ below and above Γ (NaN: not within the scan)
  double profile_hi = nan;
  double delta_chi2 = 1.0;    // the rise that defines the interval: 1, or χ²/dof where larger
  bool rugged = false;        // χ² fell below χ²_min + Δ again beyond a first crossing, or has
                              // a spike (an extremum by > Δ against its neighbouring evaluations)
                              // between the best scan point's neighbours
  bool smoothed = false;      // rugged: Γ and the interval from a parabola fitted to χ²
  // smoothed: κ = e_model²/e_data² averaged over the statistics and the last parabola's runs;
  // the interval is narrowed by √((1 + κ/N)/(1 + κ)) (the parabola averages the model's noise
  // over its N runs; χ²'s errors hold it in full). NaN: not smoothed.
  double model_variance_ratio = nan;
  double interval_narrowing = nan;  // that factor
  double chi2 = nan, chi2_dof = nan;
  std::size_t dof = 0;        // statistics used − 1
  bool converged = false;
  std::string why;
  std::vector<StatisticComparison> statistics;  // the ones used, at the fitted Γ
  double omega_min = 0.0, omega_max = 0.0;      // the frequency statistics' band (0: no limit)
  analysis::SeriesStatistics data_statistics;
  std::vector<ProfilePoint> profile;            // every Γ evaluated, in increasing Γ
  std::size_t integrations = 0;
  double dt = 0.0;                              // the data's sample interval
  std::vector<double> model_gdot;               // the model run at the fitted Γ, sampled as the data
  std::vector<std::string> warnings;
};

// Throws std::invalid_argument for bad data (RateSeriesData::validate, too short for the
// statistics' blocks), a bad experiment (StressRunExperiment::validate) or settings.
[[nodiscard]] GammaStatisticsFit fit_gamma_statistics(const RateSeriesData& data, const StressRunExperiment& experiment,
                                                      const GammaStatisticsSettings& settings = {});

}  // namespace rheochaos::fit

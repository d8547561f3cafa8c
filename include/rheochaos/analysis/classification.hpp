#pragma once
// What kind of dynamics a time series shows: stationary, jammed, periodic (with its period),
// quasi-periodic or chaotic — from the series itself (its settling, the maxima of a Poincaré
// section, the 0–1 test) and, when given, the largest Lyapunov exponent. The rules, in order:
//
//   jammed          the rate is ≤ jammed_rate in absolute value everywhere over the tail (the last
//                   tail_fraction of the series; for the model: every node's γ̇, else the series)
//   stationary      the tail's standard deviation is ≤ stationary_tolerance × max(|tail mean|,
//                   std of the whole series); or, not yet settled, a fixed point approached: λ₁ <
//                   −max(lambda_zero, lambda_significance × error), or λ₁ < −lambda_significance ×
//                   error with the oscillation dying (std of the series' second half < decay_ratio
//                   × its first half's) — then `jammed` if |tail mean| ≤ jammed_rate
//   chaotic         λ₁ > 0 significantly: λ₁ > max(lambda_zero, lambda_significance × error);
//                   without an exponent: the 0–1 test's K > chaos_K. (Given both, λ₁ decides and a
//                   disagreement is noted.)
//   periodic        the maxima repeat: for the smallest p ≤ max_multiplicity, every m_{i+p} is
//                   within period_tolerance × (series range) of m_i and every p-th return time
//                   within period_tolerance × period of their mean, the period
//   quasi-periodic  otherwise (regular: λ₁ ≈ 0 or K ≤ chaos_K, but no period)
//
// The 0–1 test runs on the series subsampled to about samples_per_period samples per mean
// return time of the maxima (an oversampled flow looks regular to it).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rheochaos/analysis/zero_one_test.hpp"

namespace rheochaos::analysis {

enum class DynamicsClass { stationary, jammed, periodic, quasi_periodic, chaotic };
// "stationary", "jammed", "periodic", "quasi-periodic", "chaotic"
[[nodiscard]] std::string_view to_string(DynamicsClass kind);

struct ClassificationSettings {
  double jammed_rate = 1e-6;
  double tail_fraction = 0.25;         // in (0, 1]
  double stationary_tolerance = 1e-4;
  double period_tolerance = 1e-3;
  int max_multiplicity = 16;
  double lambda_significance = 3.0;
  double lambda_zero = 0.005;
  double decay_ratio = 0.8;  // in (0, 1)
  double chaos_K = 0.5;
  int samples_per_period = 4;
  std::size_t min_zero_one_samples = 500;  // fewer after subsampling: no 0–1 test (noted)
  ZeroOneSettings zero_one;
  void validate() const;
};

struct LyapunovEstimate {
  double lambda = 0.0;
  double error = 0.0;  // NaN: unknown (then only lambda_zero decides)
};

struct Classification {
  DynamicsClass kind = DynamicsClass::stationary;
  std::optional<double> period;   // periodic: the orbit's period
  int multiplicity = 0;           // periodic: maxima per period (a period-p orbit)
  std::optional<double> lambda, lambda_err;  // as given
  std::optional<double> zero_one_K;          // when the 0–1 test ran
  std::optional<double> return_time;         // mean time between successive maxima
  std::size_t maxima = 0;
  double mean = 0.0, std = 0.0;              // of the series (population std)
  std::vector<std::string> notes;            // caveats and disagreements, one line each
};

// `series` is sampled every dt (> 0), at least 8 samples; `tail_max_abs`: max |rate| over the
// tail and over space if the caller knows it (jammed test), else the series' own values count.
// Throws std::invalid_argument for bad input (non-finite samples, dt ≤ 0, too short).
[[nodiscard]] Classification classify(double dt, std::span<const double> series,
                                      const ClassificationSettings& settings = {},
                                      std::optional<LyapunovEstimate> lyapunov = std::nullopt,
                                      std::optional<double> tail_max_abs = std::nullopt);

}  // namespace rheochaos::analysis

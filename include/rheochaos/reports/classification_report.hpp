#pragma once
// The JSON form of a classification (`rheochaos classify --json`, and the Python dict):
//   class ("stationary" | "jammed" | "periodic" | "quasi-periodic" | "chaotic"), period (or
//   null), multiplicity, lambda, lambda_err, zero_one_K, return_time, maxima, mean, std, notes;
//   for a model run also omega_peak, mean_gdot, std_gdot, sample_interval, samples, t_transient,
//   t_average and the Lyapunov run under "lyapunov".
#include <nlohmann/json.hpp>

#include "rheochaos/analysis/classification.hpp"
#include "rheochaos/analysis/run_classification.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json to_json(const analysis::Classification& classification);
[[nodiscard]] nlohmann::json to_json(const analysis::RunClassification& run);

}  // namespace rheochaos::reports

#pragma once
// The JSON form of a model run's summary, field for field what `rheochaos integrate --json`
// prints and writes to DIR/summary.json (and what the Python module will return):
//   t_end (reached), t_end_requested, stopped, status, failure, mean_gdot, std_gdot, samples
//   (the statistics window, pde/run_statistics.hpp), steps, rhs_evals, jac_evals (whole run),
//   resumed_from, phi, sigma, gamma, bc, scheme, integrator, parameter_fingerprint.
#include <nlohmann/json.hpp>

#include "rheochaos/pde/run.hpp"
#include "rheochaos/recording/pde_recorded_run.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json to_json(const pde::Run& run, const recording::RecordedRun& result);
// The run's parameters that the analysis commands (lyapunov, classify) report beside their
// results: phi, sigma, gamma, length, points.
[[nodiscard]] nlohmann::json run_parameters(const pde::Run& run);

}  // namespace rheochaos::reports

#pragma once
// The JSON form of a Lyapunov run (`rheochaos lyapunov --json`, and the Python dict):
//   system, lambda (largest first), lambda_err (null where not estimable, then lambda_err_why),
//   kaplan_yorke (null with kaplan_yorke_why), t_transient, t_average, t_end, qr_interval,
//   intervals, blocks, trace_average (⟨tr J⟩ over the averaging window), lambda_sum, converged,
//   stopped, steps, rhs_evals.
#include <nlohmann/json.hpp>

#include "rheochaos/analysis/lyapunov.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json to_json(const analysis::LyapunovResult& result);

}  // namespace rheochaos::reports

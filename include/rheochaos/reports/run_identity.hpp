#pragma once
// The fields naming the model run an analysis integrated (`rheochaos lyapunov --json`,
// `classify --json`, and their Python dicts): phi, sigma, gamma, length, points.
#include <nlohmann/json.hpp>

#include "rheochaos/pde/run.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json run_identity(const pde::Run& run);
// `report` with run_identity(run)'s fields added.
[[nodiscard]] nlohmann::json with_run_identity(nlohmann::json report, const pde::Run& run);

}  // namespace rheochaos::reports

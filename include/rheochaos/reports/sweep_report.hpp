#pragma once
// The JSON and text forms of a sweep's summary (`rheochaos sweep --json`): file, fingerprint,
// tasks, resumed, computed, torn_line, complete, stopped, workers, ranks, seconds, classes
// (rows per class over the whole file).
#include <nlohmann/json.hpp>
#include <string>

#include "rheochaos/sweep/sweep_run.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json to_json(const sweep::Summary& summary);
// e.g. "sweep.csv: 1024 of 1024 rows (12 read back, 1012 computed on 2 workers in 512 s); periodic 300, …"
[[nodiscard]] std::string to_text(const sweep::Summary& summary);

}  // namespace rheochaos::reports

#pragma once
// The JSON form of a series' summary statistics (analysis::series_statistics): what
// rheochaos.series_statistics() returns and `fit gamma --from statistics` reports as
// data_statistics. NaN and absent values are null.
#include <nlohmann/json.hpp>

#include "rheochaos/analysis/series_statistics.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json to_json(const analysis::SeriesStatistics& statistics);

}  // namespace rheochaos::reports

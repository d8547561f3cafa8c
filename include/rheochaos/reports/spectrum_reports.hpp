#pragma once
// The JSON form of a spectrum analysis: what `rheochaos spectrum --json` prints and what
// rheochaos.spectrum() returns (besides the arrays).
#include <nlohmann/json.hpp>
#include <string>

#include "rheochaos/analysis/spectrum_report.hpp"
#include "rheochaos/analysis/uniform_series.hpp"

namespace rheochaos::reports {

using analysis::SeriesSource;

[[nodiscard]] nlohmann::json to_json(const analysis::SpectrumReport& report, const analysis::UniformSeries& series,
                                     const analysis::SpectrumSettings& settings, const SeriesSource& source);

}  // namespace rheochaos::reports

#pragma once
// What a flow-curve fit reports as text: a few lines for a terminal, and the fitted set as a
// TOML model file that every model command reads (`--config FILE`). Formatting only: the
// callers write files. (The JSON form is reports/fit_reports.hpp.)
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/fit/model_units.hpp"
#include "rheochaos/fit/power_law_fit.hpp"

namespace rheochaos::fit {

[[nodiscard]] std::string report_text(const FlowCurveFit& fit, const PowerLawFit* law,
                                      const std::optional<ModelUnits>& units);

// The fitted set in the model's units (b = c = 1): a constant law for one data set, the power
// law for several. `header` lines go first as comments (e.g. the command that made it).
// Throws std::invalid_argument if the fit defines no valid model (not converged, c at its
// bound) or there is neither one data set nor a law.
[[nodiscard]] std::string model_file_text(const FlowCurveFit& fit, const PowerLawFit* law, const ModelUnits& units,
                                          const std::vector<std::string>& header = {});

}  // namespace rheochaos::fit

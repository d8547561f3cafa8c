#pragma once
// The directory a flow-curve fit writes (`rheochaos fit flowcurve --output DIR`, Python
// `fit_flowcurve(…, output=DIR)`): one layout for both faces (formats: notes/io-formats.md).
#include <filesystem>
#include <string>
#include <vector>

#include "rheochaos/fit/flow_curve_data.hpp"
#include "rheochaos/fit/flow_curve_study.hpp"

namespace rheochaos::recording {

// Creates `dir` if needed and writes fit.json (`fit_json`, the study's JSON report as the caller
// serialised it), residuals.csv (write_residuals) and, where the study has model units and either
// an a(φ) law or a single data set, model.toml (fit::model_file_text, read by every model command
// with --config). Returns the files written, in that order. Throws std::runtime_error naming a
// file that cannot be written.
std::vector<std::filesystem::path> write_flow_curve_fit_directory(const std::filesystem::path& dir,
                                                                  const std::string& fit_json,
                                                                  const std::vector<fit::FlowCurveData>& data,
                                                                  const fit::FlowCurveStudy& study);

}  // namespace rheochaos::recording

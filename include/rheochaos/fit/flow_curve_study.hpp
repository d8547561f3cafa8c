#pragma once
// The whole of `rheochaos fit flowcurve` as one call: the coefficients a (per data set), b, c
// (fit_flow_curves), the a(φ) power law when there are three or more packings and the model is
// valid, and the model's units when b > 0 (model_units).
#include <optional>
#include <vector>

#include "rheochaos/fit/flow_curve_data.hpp"
#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/fit/model_units.hpp"
#include "rheochaos/fit/power_law_fit.hpp"

namespace rheochaos::fit {

struct FlowCurveStudySettings {
  bool fit_law = true;             // the a(φ) law, for three or more data sets
  std::optional<double> density;   // of the data, > 0, for the length unit
  FlowCurveFitSettings fit{};      // the flow-curve fit's (solver, constraint tolerance)
};

struct FlowCurveStudy {
  FlowCurveFit flow;
  std::optional<PowerLawFit> law;
  std::optional<ModelUnits> units;
  [[nodiscard]] const PowerLawFit* law_or_null() const { return law ? &*law : nullptr; }
};

// Errors as fit_flow_curves; std::invalid_argument for a density that is not > 0.
[[nodiscard]] FlowCurveStudy study_flow_curves(const std::vector<FlowCurveData>& data,
                                               const FlowCurveStudySettings& settings = {});

}  // namespace rheochaos::fit

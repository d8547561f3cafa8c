#include "rheochaos/fit/flow_curve_study.hpp"

#include "rheochaos/base/validation.hpp"

namespace rheochaos::fit {

FlowCurveStudy study_flow_curves(const std::vector<FlowCurveData>& data, const FlowCurveStudySettings& settings) {
  if (settings.density) base::require_positive("density", *settings.density);
  FlowCurveStudy s;
  s.flow = fit_flow_curves(data, settings.fit);
  if (settings.fit_law && data.size() >= 3 && s.flow.valid_model()) s.law = fit_power_law(s.flow);
  if (s.flow.valid_model() && s.flow.b.value > 0) s.units = model_units(s.flow.b.value, s.flow.c.value, settings.density);
  return s;
}

}  // namespace rheochaos::fit

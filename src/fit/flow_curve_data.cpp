#include "rheochaos/fit/flow_curve_data.hpp"

#include <cmath>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::fit {
namespace {

std::string where(const FlowCurveData& d, std::size_t i) {
  return (d.source.empty() ? std::string("flow curve") : d.source) + ", point " + std::to_string(i + 1);
}

}  // namespace

void FlowCurveData::validate() const {
  const std::string name = source.empty() ? std::string("flow curve") : source;
  if (sigma.empty()) throw std::invalid_argument(name + ": no data points");
  if (gdot.size() != sigma.size()) {
    throw std::invalid_argument(name + ": " + std::to_string(sigma.size()) + " stresses but " +
                                std::to_string(gdot.size()) + " strain rates");
  }
  for (const auto* errors : {&sigma_err, &gdot_err}) {
    if (!errors->empty() && errors->size() != sigma.size()) {
      throw std::invalid_argument(name + ": " + std::to_string(errors->size()) + " errors for " +
                                  std::to_string(sigma.size()) + " points");
    }
  }
  if (!jammed.empty() && jammed.size() != sigma.size()) {
    throw std::invalid_argument(name + ": " + std::to_string(jammed.size()) + " jammed flags for " +
                                std::to_string(sigma.size()) + " points");
  }
  if (!std::isnan(phi) && !(phi > 0.0 && phi < 1.0)) {
    throw std::invalid_argument(name + ": phi = " + base::format_value(phi) + " is not in (0, 1)");
  }
  for (std::size_t i = 0; i < sigma.size(); ++i) {
    if (!std::isfinite(sigma[i]) || sigma[i] <= 0.0) {
      throw std::invalid_argument(where(*this, i) + ": sigma = " + base::format_value(sigma[i]) +
                                  " (the flow curve is fitted for sigma > 0)");
    }
    if (!std::isfinite(gdot[i])) {
      throw std::invalid_argument(where(*this, i) + ": strain rate = " + base::format_value(gdot[i]) + " is not finite");
    }
    if (is_jammed(i)) continue;  // a constraint: its rate and errors are not used
    if (gdot[i] <= 0.0) {
      throw std::invalid_argument(where(*this, i) + ": strain rate = " + base::format_value(gdot[i]) +
                                  " at sigma = " + base::format_value(sigma[i]) +
                                  ": a jammed point, which constrains g(sigma) <= 0 rather than being fitted as a "
                                  "rate; flag it as jammed (--jammed-below RATE or a 'jammed' column)");
    }
    double total = 0.0;
    for (const auto& [label, errors] : {std::pair{"sigma error", &sigma_err}, std::pair{"rate error", &gdot_err}}) {
      if (errors->empty()) continue;
      const double e = (*errors)[i];
      if (!std::isfinite(e) || e < 0.0) {
        throw std::invalid_argument(where(*this, i) + ": " + label + " = " + base::format_value(e) +
                                    " (errors must be finite and >= 0; NaN means it was not estimated)");
      }
      total += e;
    }
    if (has_errors() && total == 0.0) {
      throw std::invalid_argument(where(*this, i) + ": both errors are 0, which would give the point infinite weight");
    }
  }
}

std::size_t FlowCurveData::jammed_count() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < jammed.size(); ++i) n += jammed[i] ? 1 : 0;
  return n;
}

std::size_t FlowCurveData::mark_jammed_below(double rate) {
  base::require_finite("jammed-below rate", rate);
  if (jammed.empty()) jammed.assign(sigma.size(), false);
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < sigma.size() && i < gdot.size(); ++i) {
    if (!jammed[i] && gdot[i] <= rate) {
      jammed[i] = true;
      ++flagged;
    }
  }
  return flagged;
}

std::size_t FlowCurveData::drop_unestimated_errors() {
  std::size_t kept = 0;
  const std::size_t n = sigma.size();
  for (std::size_t i = 0; i < n; ++i) {
    const bool unestimated = (!sigma_err.empty() && std::isnan(sigma_err[i])) || (!gdot_err.empty() && std::isnan(gdot_err[i]));
    if (unestimated && !is_jammed(i)) continue;  // a constraint does not use its errors
    if (!jammed.empty()) jammed[kept] = jammed[i];
    sigma[kept] = sigma[i];
    gdot[kept] = gdot[i];
    if (!sigma_err.empty()) sigma_err[kept] = sigma_err[i];
    if (!gdot_err.empty()) gdot_err[kept] = gdot_err[i];
    ++kept;
  }
  sigma.resize(kept);
  gdot.resize(kept);
  if (!jammed.empty()) jammed.resize(kept);
  if (!sigma_err.empty()) sigma_err.resize(kept);
  if (!gdot_err.empty()) gdot_err.resize(kept);
  return n - kept;
}

}  // namespace rheochaos::fit

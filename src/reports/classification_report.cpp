#include "rheochaos/reports/classification_report.hpp"

#include <string>

#include "rheochaos/reports/json_values.hpp"
#include "rheochaos/reports/lyapunov_report.hpp"

namespace rheochaos::reports {

nlohmann::json to_json(const analysis::Classification& c) {
  nlohmann::json j;
  j["class"] = std::string(analysis::to_string(c.kind));
  j["period"] = number_or_null(c.period);
  j["multiplicity"] = c.multiplicity;
  j["lambda"] = number_or_null(c.lambda);
  j["lambda_err"] = number_or_null(c.lambda_err);
  j["zero_one_K"] = number_or_null(c.zero_one_K);
  j["return_time"] = number_or_null(c.return_time);
  j["maxima"] = c.maxima;
  j["mean"] = number_or_null(c.mean);
  j["std"] = number_or_null(c.std);
  j["notes"] = c.notes;
  return j;
}

nlohmann::json to_json(const analysis::RunClassification& r) {
  nlohmann::json j = to_json(r.classification);
  j["omega_peak"] = number_or_null(r.omega_peak);
  j["mean_gdot"] = number_or_null(r.mean_gdot);
  j["std_gdot"] = number_or_null(r.std_gdot);
  j["sample_interval"] = r.sample_interval;
  j["samples"] = r.mean_gdot_series.size();
  j["t_transient"] = r.lyapunov.t_transient;
  j["t_average"] = r.lyapunov.t_average;
  j["lyapunov"] = to_json(r.lyapunov);
  return j;
}

}  // namespace rheochaos::reports

#include "rheochaos/reports/lyapunov_report.hpp"

#include <numeric>

#include "rheochaos/reports/json_values.hpp"

namespace rheochaos::reports {

nlohmann::json to_json(const analysis::LyapunovResult& r) {
  nlohmann::json j;
  j["system"] = r.system;
  j["lambda"] = nlohmann::json::array();
  j["lambda_err"] = nlohmann::json::array();
  for (std::size_t i = 0; i < r.lambda.size(); ++i) {
    j["lambda"].push_back(number_or_null(r.lambda[i]));
    j["lambda_err"].push_back(number_or_null(r.lambda_err[i]));
  }
  if (r.lambda_err_why) j["lambda_err_why"] = *r.lambda_err_why;
  j["kaplan_yorke"] = number_or_null(r.kaplan_yorke);
  if (r.kaplan_yorke_why) j["kaplan_yorke_why"] = *r.kaplan_yorke_why;
  j["t_transient"] = r.t_transient;
  j["t_average"] = r.t_average;
  j["t_end"] = r.t_end;
  j["qr_interval"] = r.qr_interval;
  j["intervals"] = r.intervals;
  j["blocks"] = r.blocks;
  j["trace_average"] = number_or_null(r.trace_average);
  j["lambda_sum"] = number_or_null(std::accumulate(r.lambda.begin(), r.lambda.end(), 0.0));
  j["converged"] = r.converged;
  j["stopped"] = r.stopped;
  j["steps"] = r.statistics.steps;
  j["rhs_evals"] = r.statistics.rhs_evals;
  return j;
}

}  // namespace rheochaos::reports

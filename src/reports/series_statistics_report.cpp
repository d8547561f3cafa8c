#include "rheochaos/reports/series_statistics_report.hpp"

#include "rheochaos/reports/json_values.hpp"

namespace rheochaos::reports {

nlohmann::json to_json(const analysis::SeriesStatistics& s) {
  nlohmann::json j;
  j["samples"] = s.samples;
  j["mean"] = number_or_null(s.mean);
  j["mean_err"] = number_or_null(s.mean_err);
  j["std"] = number_or_null(s.std);
  j["std_err"] = number_or_null(s.std_err);
  j["omega_peak"] = number_or_null(s.omega);
  j["omega_peak_err"] = number_or_null(s.omega_err);
  j["omega_centroid"] = number_or_null(s.omega_centroid);
  j["omega_centroid_err"] = number_or_null(s.omega_centroid_err);
  j["samples_per_period"] = number_or_null(s.samples_per_period);
  j["sampling_warning"] = s.sampling_warning ? nlohmann::json(*s.sampling_warning) : nlohmann::json(nullptr);
  j["block_mean"] = numbers(s.block_mean);
  j["block_std"] = numbers(s.block_std);
  j["block_centroid"] = numbers(s.block_centroid);
  return j;
}

}  // namespace rheochaos::reports

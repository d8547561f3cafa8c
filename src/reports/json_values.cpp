#include "rheochaos/reports/json_values.hpp"

#include <cmath>

namespace rheochaos::reports {

nlohmann::json number_or_null(double value) {
  if (!std::isfinite(value)) return nullptr;
  return value;
}

nlohmann::json number_or_null(const std::optional<double>& value) {
  return value ? number_or_null(*value) : nlohmann::json(nullptr);
}

nlohmann::json numbers(const std::vector<double>& values) {
  nlohmann::json list = nlohmann::json::array();
  for (double v : values) list.push_back(number_or_null(v));
  return list;
}

nlohmann::json interval_or_null(const std::optional<base::Interval>& interval) {
  if (!interval) return nullptr;
  return nlohmann::json::array({interval->lo, interval->hi});
}

}  // namespace rheochaos::reports

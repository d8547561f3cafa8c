#pragma once
// JSON building blocks shared by every report: numbers that may be absent or non-finite become
// null, intervals become [lo, hi].
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "rheochaos/base/interval.hpp"

namespace rheochaos::reports {

// A finite double, or null for NaN/±inf/absent.
[[nodiscard]] nlohmann::json number_or_null(double value);
[[nodiscard]] nlohmann::json number_or_null(const std::optional<double>& value);
// The values as a list, each number_or_null.
[[nodiscard]] nlohmann::json numbers(const std::vector<double>& values);
// [lo, hi], or null.
[[nodiscard]] nlohmann::json interval_or_null(const std::optional<base::Interval>& interval);

}  // namespace rheochaos::reports

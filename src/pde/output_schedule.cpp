#include "rheochaos/pde/output_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::pde {

void OutputSchedule::validate() const {
  using base::format_value;
  base::require_finite("t_start", t_start);
  base::require_finite("t_end", t_end);
  if (!(t_end > t_start)) {
    throw std::invalid_argument("t_end = " + format_value(t_end) + " must be > t_start = " + format_value(t_start));
  }
  if (times.empty()) {
    base::require_positive("output interval", interval);
    return;
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    base::require_finite("output time", times[i]);
    if (times[i] <= t_start || times[i] > t_end || (i > 0 && times[i] <= times[i - 1])) {
      throw std::invalid_argument("output time " + format_value(times[i]) +
                                  " is not strictly increasing within (t_start, t_end]");
    }
  }
}

bool OutputSchedule::is_end(double t) const { return t >= t_end - 1e-12 * std::max(1.0, std::fabs(t_end)); }

std::vector<double> OutputSchedule::times_after(double t0) const {
  std::vector<double> out;
  const double eps = 1e-12 * std::max(1.0, std::fabs(t_end));
  if (!times.empty()) {
    for (double t : times)
      if (t > t0 + eps) out.push_back(t);
  } else {
    for (long k = 1;; ++k) {
      const double t = t_start + static_cast<double>(k) * interval;
      if (t > t_end - eps) break;
      if (t > t0 + eps) out.push_back(t);
    }
  }
  if (out.empty() || out.back() < t_end - eps) out.push_back(t_end);
  return out;
}

}  // namespace rheochaos::pde

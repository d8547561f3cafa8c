#include "rheochaos/pde/run_statistics.hpp"

#include <cmath>
#include <limits>

#include "rheochaos/base/statistics.hpp"

namespace rheochaos::pde {

RunStatistics run_statistics(std::span<const OutputSample> samples, const OutputSchedule& schedule) {
  RunStatistics s;
  s.from = schedule.statistics_start();
  s.to = schedule.t_end;
  base::RunningStatistics gdot;
  double previous = -std::numeric_limits<double>::infinity();
  for (const auto& sample : samples) {
    if (!(sample.t > previous)) continue;
    previous = sample.t;
    if (sample.t >= s.from && sample.t <= s.to) gdot.add(sample.mean_gdot);
  }
  s.samples = static_cast<long>(gdot.count());
  s.mean_gdot = gdot.mean();
  s.std_gdot = gdot.standard_deviation();
  return s;
}

}  // namespace rheochaos::pde

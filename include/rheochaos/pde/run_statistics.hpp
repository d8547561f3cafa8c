#pragma once
// The statistics of a run: mean and (population) standard deviation of the spatial mean strain
// rate ⟨γ̇⟩(t) = (1/L)∫γ̇ dy over the output times in the window [(t_start + t_end)/2, t_end]
// (OutputSchedule::statistics_start). Computed from the whole output series — the part before
// a resume included — so a run stopped and resumed, or extended to a later t_end, reports what
// the uninterrupted run reports. Numerically stable (base::RunningStatistics).
#include <span>

#include "rheochaos/pde/output_schedule.hpp"

namespace rheochaos::pde {

// One output time's scalar that the statistics use.
struct OutputSample {
  double t = 0.0;
  double mean_gdot = 0.0;
};

struct RunStatistics {
  double from = 0.0, to = 0.0;  // the window
  long samples = 0;             // output times in it
  double mean_gdot = 0.0;       // NaN without samples
  double std_gdot = 0.0;        // population standard deviation; NaN without samples
};

// Over the samples with from ≤ t ≤ to; a sample whose t is not after the previous one's (a
// resume point reported twice) is counted once.
[[nodiscard]] RunStatistics run_statistics(std::span<const OutputSample> samples, const OutputSchedule& schedule);

}  // namespace rheochaos::pde

#pragma once
// When a run reports its state: from t_start to t_end every `interval` (or at the given
// `times`), and over which window its statistics are taken.
//
// Output times are t_start + k·interval (k = 1, 2, …, and t_end itself), or `times` if given
// (then t_end too if it is not the last). The statistics window is the second half,
// [(t_start + t_end)/2, t_end]: extending t_end (a resume with a longer run) moves it.
#include <vector>

namespace rheochaos::pde {

struct OutputSchedule {
  double t_start = 0.0;
  double t_end = 100.0;        // > t_start
  double interval = 1.0;       // > 0; ignored if `times` is non-empty
  std::vector<double> times;   // strictly increasing, in (t_start, t_end]

  // Throws std::invalid_argument with a one-line message naming the offending value.
  void validate() const;
  // The output times after t0 (t0 itself excluded), ending with t_end.
  [[nodiscard]] std::vector<double> times_after(double t0) const;
  // Start of the statistics window, (t_start + t_end)/2.
  [[nodiscard]] double statistics_start() const { return 0.5 * (t_start + t_end); }
  // True if t is t_end (to rounding of the output grid).
  [[nodiscard]] bool is_end(double t) const;
};

}  // namespace rheochaos::pde

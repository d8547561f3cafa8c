#pragma once
// A one-line progress bar for long runs: simulated time, rate (simulated time per wall
// second) and ETA, redrawn in place with '\r' at most every `min_interval` seconds. By
// default it draws only when the stream is a terminal (isatty), so logs and pipes stay clean.
#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace rheochaos::io {

// The bar's text for a state, without '\r' (pure; for tests and other front ends), e.g.
//   "[##########          ]  50.0%  t = 5 / 10  rate 2.5 /s  ETA 2s"
// rate ≤ 0 or not finite: "rate --", "ETA --".
[[nodiscard]] std::string format_progress(double t, double t_start, double t_end, double rate,
                                          int bar_width = 30);
// "42s", "3m07s", "2h05m", "--" for negative or non-finite values.
[[nodiscard]] std::string format_duration(double seconds);

class ProgressBar {
 public:
  enum class Mode { automatic, always, never };

  // t_start: simulated time at which this process starts (a resumed run starts later).
  ProgressBar(double t_start, double t_end, std::FILE* stream = stderr, Mode mode = Mode::automatic,
              double min_interval = 0.2);
  // "auto" | "always" | "never"; throws std::invalid_argument naming the text otherwise.
  [[nodiscard]] static Mode parse_mode(std::string_view name);
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar();  // finish()

  [[nodiscard]] bool enabled() const { return enabled_; }
  // Redraws if enabled and at least min_interval has passed since the last draw.
  void update(double t);
  // Draws the final state and ends the line (once).
  void finish();

 private:
  void draw(double t);
  using Clock = std::chrono::steady_clock;
  double t_start_, t_end_, min_interval_;
  std::FILE* stream_;
  bool enabled_;
  bool drawn_ = false;
  bool finished_ = false;
  double last_t_;
  Clock::time_point started_, last_draw_;
};

}  // namespace rheochaos::io

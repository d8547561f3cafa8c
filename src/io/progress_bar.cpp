#include "rheochaos/io/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rheochaos::io {
namespace {

std::string general(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  char text[32];
  const auto total = static_cast<long long>(std::llround(seconds));
  if (total < 60) {
    std::snprintf(text, sizeof text, "%llds", total);
  } else if (total < 3600) {
    std::snprintf(text, sizeof text, "%lldm%02llds", total / 60, total % 60);
  } else {
    std::snprintf(text, sizeof text, "%lldh%02lldm", total / 3600, (total % 3600) / 60);
  }
  return text;
}

std::string format_progress(double t, double t_start, double t_end, double rate, int bar_width) {
  const double span = t_end - t_start;
  double fraction = span > 0 ? (t - t_start) / span : 1.0;
  if (!std::isfinite(fraction)) fraction = 0.0;
  fraction = std::clamp(fraction, 0.0, 1.0);
  const int width = std::max(bar_width, 1);
  const int filled = static_cast<int>(std::floor(fraction * width + 1e-9));
  std::string text(1, '[');
  text.append(static_cast<std::size_t>(filled), '#');
  text.append(static_cast<std::size_t>(width - filled), ' ');
  text += ']';
  char percent[16];
  std::snprintf(percent, sizeof percent, " %5.1f%%", 100.0 * fraction);
  text += percent;
  text += "  t = " + general(t) + " / " + general(t_end);
  const bool has_rate = std::isfinite(rate) && rate > 0;
  text += has_rate ? "  rate " + general(rate) + " /s" : "  rate --";
  text += "  ETA " + (has_rate ? format_duration(std::max(t_end - t, 0.0) / rate) : std::string("--"));
  return text;
}

ProgressBar::Mode ProgressBar::parse_mode(std::string_view name) {
  if (name == "auto") return Mode::automatic;
  if (name == "always") return Mode::always;
  if (name == "never") return Mode::never;
  throw std::invalid_argument("progress '" + std::string(name) + "' is none of auto, always, never");
}

ProgressBar::ProgressBar(double t_start, double t_end, std::FILE* stream, Mode mode, double min_interval)
    : t_start_(t_start),
      t_end_(t_end),
      min_interval_(min_interval),
      stream_(stream),
      enabled_(mode == Mode::always || (mode == Mode::automatic && stream && ::isatty(::fileno(stream)) == 1)),
      last_t_(t_start),
      started_(Clock::now()),
      last_draw_(started_) {
  if (!stream_) enabled_ = false;
}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::draw(double t) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
  const double rate = elapsed > 0 ? (t - t_start_) / elapsed : 0.0;
  std::fprintf(stream_, "\r%s\x1b[K", format_progress(t, t_start_, t_end_, rate).c_str());
  std::fflush(stream_);
  drawn_ = true;
}

void ProgressBar::update(double t) {
  last_t_ = t;
  if (!enabled_ || finished_) return;
  const auto now = Clock::now();
  if (drawn_ && std::chrono::duration<double>(now - last_draw_).count() < min_interval_) return;
  last_draw_ = now;
  draw(t);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (!enabled_) return;
  draw(last_t_);
  std::fputc('\n', stream_);
  std::fflush(stream_);
}

}  // namespace rheochaos::io

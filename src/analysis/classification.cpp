#include "rheochaos/analysis/classification.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rheochaos/base/statistics.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::analysis {
namespace {

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

struct Maximum {
  double t, value;
};

// Local maxima, each refined by the parabola through it and its neighbours.
std::vector<Maximum> maxima_of(double dt, std::span<const double> x) {
  std::vector<Maximum> out;
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    if (!(x[i] > x[i - 1] && x[i] >= x[i + 1])) continue;
    const double a = x[i - 1], b = x[i], c = x[i + 1];
    const double curvature = a - 2 * b + c;
    const double offset = curvature < 0 ? 0.5 * (a - c) / curvature : 0.0;
    out.push_back({(static_cast<double>(i) + offset) * dt, b - 0.25 * (a - c) * offset});
  }
  return out;
}

// The smallest p whose maxima and return times repeat, or 0.
int repeating_multiplicity(const std::vector<Maximum>& m, double range, const ClassificationSettings& s,
                           double* period) {
  for (int p = 1; p <= s.max_multiplicity; ++p) {
    const auto step = static_cast<std::size_t>(p);
    if (m.size() < 3 * step) break;
    double mean = 0;
    const std::size_t pairs = m.size() - step;
    bool values_repeat = true;
    for (std::size_t i = 0; i < pairs && values_repeat; ++i) {
      values_repeat = std::abs(m[i + step].value - m[i].value) <= s.period_tolerance * range;
      mean += m[i + step].t - m[i].t;
    }
    if (!values_repeat) continue;
    mean /= static_cast<double>(pairs);
    bool times_repeat = true;
    for (std::size_t i = 0; i < pairs && times_repeat; ++i) {
      times_repeat = std::abs(m[i + step].t - m[i].t - mean) <= s.period_tolerance * mean;
    }
    if (times_repeat) {
      *period = mean;
      return p;
    }
  }
  return 0;
}

// λ₁ < 0 by more than lambda_significance errors but above −lambda_zero (too slow to count as
// a fixed point by itself), and the oscillation visibly dying: the std of the series' second half
// below decay_ratio × that of its first (halves of the whole series, not of the tail: a slow
// decay shows over the longer span, and each half holds many periods, so a steady cycle's ratio
// stays near 1). A limit cycle or torus keeps its amplitude, so a slightly negative λ₁ (the
// estimate's bias) cannot make it a fixed point.
bool slowly_decaying(std::span<const double> series, const LyapunovEstimate& lyapunov, const ClassificationSettings& s) {
  if (!std::isfinite(lyapunov.error) || lyapunov.lambda >= 0 ||
      lyapunov.lambda > -s.lambda_significance * lyapunov.error) {
    return false;
  }
  base::RunningStatistics first, second;
  const std::size_t half = series.size() / 2;
  for (std::size_t i = 0; i < series.size(); ++i) (i < half ? first : second).add(series[i]);
  return second.standard_deviation() < s.decay_ratio * first.standard_deviation();
}

}  // namespace

std::string_view to_string(DynamicsClass kind) {
  switch (kind) {
    case DynamicsClass::stationary: return "stationary";
    case DynamicsClass::jammed: return "jammed";
    case DynamicsClass::periodic: return "periodic";
    case DynamicsClass::quasi_periodic: return "quasi-periodic";
    case DynamicsClass::chaotic: return "chaotic";
  }
  return "stationary";
}

void ClassificationSettings::validate() const {
  base::require_non_negative("jammed rate", jammed_rate);
  base::require_positive("tail fraction", tail_fraction);
  if (tail_fraction > 1) bad("tail fraction = " + base::format_value(tail_fraction) + " must be <= 1");
  base::require_positive("stationary tolerance", stationary_tolerance);
  base::require_positive("period tolerance", period_tolerance);
  if (max_multiplicity < 1) bad("max multiplicity = " + std::to_string(max_multiplicity) + " must be >= 1");
  base::require_non_negative("lambda significance", lambda_significance);
  base::require_non_negative("lambda zero", lambda_zero);
  if (!(decay_ratio > 0 && decay_ratio < 1)) bad("decay ratio = " + base::format_value(decay_ratio) + " must be in (0, 1)");
  base::require_finite("chaos K", chaos_K);
  if (samples_per_period < 1) bad("samples per period = " + std::to_string(samples_per_period) + " must be >= 1");
  zero_one.validate();
}

Classification classify(double dt, std::span<const double> x, const ClassificationSettings& s,
                        std::optional<LyapunovEstimate> lyapunov, std::optional<double> tail_max_abs) {
  s.validate();
  base::require_positive("sample interval", dt);
  constexpr std::size_t min_samples = 8;
  if (x.size() < min_samples) {
    bad("a series of " + std::to_string(x.size()) + " samples is too short to classify (at least " +
        std::to_string(min_samples) + ")");
  }
  for (double v : x) base::require_finite("series value", v);
  Classification c;
  base::RunningStatistics all, tail;
  const auto tail_start = x.size() - std::max<std::size_t>(2, static_cast<std::size_t>(s.tail_fraction * static_cast<double>(x.size())));
  double tail_abs = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    all.add(x[i]);
    if (i >= tail_start) {
      tail.add(x[i]);
      tail_abs = std::max(tail_abs, std::abs(x[i]));
    }
  }
  c.mean = all.mean();
  c.std = all.standard_deviation();
  if (lyapunov) {
    c.lambda = lyapunov->lambda;
    if (std::isfinite(lyapunov->error)) c.lambda_err = lyapunov->error;
  }
  const double lambda_margin =
      lyapunov ? std::max(s.lambda_zero, std::isfinite(lyapunov->error) ? s.lambda_significance * lyapunov->error : 0.0)
               : 0.0;

  // Settled?
  if (tail_max_abs.value_or(tail_abs) <= s.jammed_rate) {
    c.kind = DynamicsClass::jammed;
    return c;
  }
  const bool settled = tail.standard_deviation() <= s.stationary_tolerance * std::max(std::abs(tail.mean()), c.std);
  if (settled) {
    c.kind = DynamicsClass::stationary;
    return c;
  }
  if (lyapunov && (lyapunov->lambda < -lambda_margin || slowly_decaying(x, *lyapunov, s))) {
    // A fixed point not reached yet; γ̇ → 0 (mean 0 within the jammed rate) is the jammed one.
    c.notes.push_back("lambda_1 = " + base::format_value(lyapunov->lambda) +
                      " < 0: a fixed point, but the series has not settled on it yet");
    c.kind = std::abs(tail.mean()) <= s.jammed_rate ? DynamicsClass::jammed : DynamicsClass::stationary;
    return c;
  }

  // Poincaré section at the maxima; the 0–1 test at about samples_per_period per return time.
  const auto maxima = maxima_of(dt, x);
  c.maxima = maxima.size();
  std::size_t stride = 1;
  if (maxima.size() >= 2) {
    c.return_time = (maxima.back().t - maxima.front().t) / static_cast<double>(maxima.size() - 1);
    stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(*c.return_time / s.samples_per_period / dt)));
  }
  std::vector<double> sub;
  for (std::size_t i = 0; i < x.size(); i += stride) sub.push_back(x[i]);
  if (sub.size() >= s.min_zero_one_samples) {
    c.zero_one_K = zero_one_test(sub, s.zero_one).K;
  } else {
    c.notes.push_back("no 0-1 test: " + std::to_string(sub.size()) + " samples at one per " +
                      base::format_value(static_cast<double>(stride) * dt) + " are fewer than " +
                      std::to_string(s.min_zero_one_samples) + " (a longer series is needed)");
  }

  bool chaotic = false;
  if (lyapunov) {
    chaotic = lyapunov->lambda > lambda_margin;
    if (c.zero_one_K && chaotic != (*c.zero_one_K > s.chaos_K)) {
      c.notes.push_back("the 0-1 test (K = " + base::format_value(*c.zero_one_K) + ") disagrees with lambda_1 = " +
                        base::format_value(lyapunov->lambda) + "; lambda_1 decides");
    }
  } else {
    chaotic = c.zero_one_K && *c.zero_one_K > s.chaos_K;
  }
  if (chaotic) {
    c.kind = DynamicsClass::chaotic;
    return c;
  }
  const double range = *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
  double period = 0;
  c.multiplicity = repeating_multiplicity(maxima, range, s, &period);
  if (c.multiplicity > 0) {
    c.kind = DynamicsClass::periodic;
    c.period = period;
    return c;
  }
  if (maxima.size() < 3 * static_cast<std::size_t>(s.max_multiplicity)) {
    c.notes.push_back("only " + std::to_string(maxima.size()) + " maxima: periods of up to " +
                      std::to_string(maxima.size() / 3) + " of them tested");
  }
  c.kind = DynamicsClass::quasi_periodic;
  return c;
}

}  // namespace rheochaos::analysis

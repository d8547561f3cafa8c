#pragma once
// One axis of a sweep: a model parameter (φ, σ₀, Γ or L) at `points` values from `first` to
// `last`, linearly or logarithmically spaced. Text form (the CLI's --x/--y):
//
//   NAME:FIRST:LAST:POINTS[:lin|log]     e.g. phi:0.79:0.82:32, sigma:1e-3:1:32:log
//
// NAME is phi, sigma, gamma (or Gamma) or length (or L); the spacing defaults to lin.
#include <string>
#include <string_view>
#include <vector>

namespace rheochaos::sweep {

enum class Parameter { phi, sigma, gamma, length };
[[nodiscard]] std::string_view to_string(Parameter parameter);  // "phi" | "sigma" | "gamma" | "length"
// std::invalid_argument naming the text and the choices.
[[nodiscard]] Parameter parse_parameter(std::string_view name);

enum class Spacing { linear, logarithmic };
[[nodiscard]] std::string_view to_string(Spacing spacing);  // "lin" | "log"

struct Axis {
  Parameter parameter = Parameter::phi;
  double first = 0.0, last = 0.0;
  int points = 1;
  Spacing spacing = Spacing::linear;

  // Throws std::invalid_argument naming the value: points < 1, a non-finite end, an empty range
  // (first ≥ last with more than one point, or first ≠ last with one), log spacing with
  // first ≤ 0. (Whether the values suit the model is SweepSettings::validate's business.)
  void validate() const;
  // The values, first to last: linear first + i (last − first)/(points − 1), logarithmic
  // first (last/first)^(i/(points − 1)); the ends exactly.
  [[nodiscard]] std::vector<double> values() const;
  // "phi:0.79:0.82:32:lin" (round-trips through parse_axis).
  [[nodiscard]] std::string text() const;
};

// Parses and validates the text form; std::invalid_argument naming the text and what is wrong.
[[nodiscard]] Axis parse_axis(std::string_view text);

}  // namespace rheochaos::sweep

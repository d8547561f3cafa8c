#include "rheochaos/sweep/axis.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::sweep {
namespace {

using base::format_value;

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const auto end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

double parse_number(std::string_view axis, std::string_view what, std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double value = s.empty() ? std::nan("") : std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    throw std::invalid_argument("sweep axis '" + std::string(axis) + "': " + std::string(what) + " '" + s +
                                "' is not a number");
  }
  return value;
}

}  // namespace

std::string_view to_string(Parameter parameter) {
  switch (parameter) {
    case Parameter::phi: return "phi";
    case Parameter::sigma: return "sigma";
    case Parameter::gamma: return "gamma";
    case Parameter::length: return "length";
  }
  return "?";
}

Parameter parse_parameter(std::string_view name) {
  if (name == "phi") return Parameter::phi;
  if (name == "sigma") return Parameter::sigma;
  if (name == "gamma" || name == "Gamma") return Parameter::gamma;
  if (name == "length" || name == "L") return Parameter::length;
  throw std::invalid_argument("unknown sweep axis '" + std::string(name) + "' (phi, sigma, gamma, length)");
}

std::string_view to_string(Spacing spacing) { return spacing == Spacing::linear ? "lin" : "log"; }

void Axis::validate() const {
  const std::string name(to_string(parameter));
  if (points < 1) throw std::invalid_argument("sweep axis " + name + ": " + std::to_string(points) + " points (>= 1)");
  base::require_finite("sweep axis " + name + " start", first);
  base::require_finite("sweep axis " + name + " end", last);
  if ((points > 1 && !(first < last)) || (points == 1 && first != last)) {
    throw std::invalid_argument("sweep axis " + name + ": empty range " + format_value(first) + " to " +
                                format_value(last) + " with " + std::to_string(points) +
                                " points (start < end, or start = end for one point)");
  }
  if (spacing == Spacing::logarithmic && !(first > 0)) {
    throw std::invalid_argument("sweep axis " + name + ": log spacing needs a start > 0, not " + format_value(first));
  }
}

std::vector<double> Axis::values() const {
  validate();
  std::vector<double> v(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    if (points == 1 || i == 0) {
      v[static_cast<std::size_t>(i)] = first;
    } else if (i == points - 1) {
      v[static_cast<std::size_t>(i)] = last;
    } else {
      const double f = static_cast<double>(i) / (points - 1);
      v[static_cast<std::size_t>(i)] = spacing == Spacing::linear ? first + f * (last - first) : first * std::pow(last / first, f);
    }
  }
  return v;
}

std::string Axis::text() const {
  return std::string(to_string(parameter)) + ":" + format_value(first) + ":" + format_value(last) + ":" +
         std::to_string(points) + ":" + std::string(to_string(spacing));
}

Axis parse_axis(std::string_view text) {
  const auto parts = split(text, ':');
  if (parts.size() < 4 || parts.size() > 5) {
    throw std::invalid_argument("sweep axis '" + std::string(text) + "' is not NAME:FIRST:LAST:POINTS[:lin|log]");
  }
  Axis axis;
  axis.parameter = parse_parameter(parts[0]);
  axis.first = parse_number(text, "start", parts[1]);
  axis.last = parse_number(text, "end", parts[2]);
  const double points = parse_number(text, "points", parts[3]);
  if (points != std::floor(points) || points < 0 || points > 1e6) {
    throw std::invalid_argument("sweep axis '" + std::string(text) + "': points '" + std::string(parts[3]) +
                                "' is not a count");
  }
  axis.points = static_cast<int>(points);
  if (parts.size() == 5) {
    if (parts[4] == "lin") {
      axis.spacing = Spacing::linear;
    } else if (parts[4] == "log") {
      axis.spacing = Spacing::logarithmic;
    } else {
      throw std::invalid_argument("sweep axis '" + std::string(text) + "': spacing '" + std::string(parts[4]) +
                                  "' is not lin or log");
    }
  }
  axis.validate();
  return axis;
}

}  // namespace rheochaos::sweep

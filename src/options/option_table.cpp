#include "rheochaos/options/option_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::options {
namespace {

[[noreturn]] void refuse(const std::string& name, const std::string& why) {
  throw std::invalid_argument("--" + name + ": " + why);
}

const std::string& single(const std::string& name, const std::vector<std::string>& values) {
  if (values.size() != 1) refuse(name, "takes one value, not " + std::to_string(values.size()));
  if (values.front().empty()) refuse(name, "empty value");
  return values.front();
}

double parse_number(const std::string& name, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0') refuse(name, "'" + text + "' is not a number");
  if (!std::isfinite(value)) refuse(name, "value " + text + " is not a finite number");
  return value;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) {
    if (!s.empty()) s += " | ";
    s += n;
  }
  return s;
}

}  // namespace

namespace detail {

const std::string& single_value(const std::string& name, const std::vector<std::string>& values) {
  return single(name, values);
}

long long parse_signed(const std::string& name, const std::string& text, long long min, long long max) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0') refuse(name, "'" + text + "' is not a whole number");
  if (errno == ERANGE || value < min || value > max) refuse(name, "'" + text + "' is out of range");
  return value;
}

unsigned long long parse_unsigned(const std::string& name, const std::string& text, unsigned long long max) {
  char* end = nullptr;
  errno = 0;
  if (text.find('-') != std::string::npos) refuse(name, "'" + text + "' is not a whole number >= 0");
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0') refuse(name, "'" + text + "' is not a whole number >= 0");
  if (errno == ERANGE || value > max) refuse(name, "'" + text + "' is out of range");
  return value;
}

}  // namespace detail

Option& OptionTable::add(const std::string& name, Kind kind, const std::string& help, const std::string& shown,
                         std::function<void(const std::vector<std::string>&)> assign) {
  if (find(name)) throw std::logic_error("option '" + name + "' declared twice");
  Option& o = options_.emplace_back();
  o.name = name;
  o.kind = kind;
  o.help = help;
  o.group = group_;
  o.shown_default = shown;
  o.assign = std::move(assign);
  return o;
}

const Option* OptionTable::find(const std::string& name) const {
  for (const auto& o : options_) {
    if (o.name == name) return &o;
  }
  return nullptr;
}

void OptionTable::set(const std::string& name, const std::vector<std::string>& values) {
  const auto it = std::find_if(options_.begin(), options_.end(), [&](const Option& o) { return o.name == name; });
  if (it == options_.end()) throw std::invalid_argument("unknown option '" + name + "'");
  it->assign(values);
  it->given = true;
  it->given_values = values;
}

bool OptionTable::given(const std::string& name) const {
  const Option* option = find(name);
  return option != nullptr && option->given;
}

Option& OptionTable::number(const std::string& name, double& field, const std::string& help) {
  return add(name, Kind::number, help, base::format_value(field),
              [&field, name](const std::vector<std::string>& v) { field = parse_number(name, single(name, v)); });
}

Option& OptionTable::number(const std::string& name, std::optional<double>& field, const std::string& help) {
  return add(name, Kind::number, help, field ? base::format_value(*field) : "",
              [&field, name](const std::vector<std::string>& v) { field = parse_number(name, single(name, v)); });
}

Option& OptionTable::text(const std::string& name, std::string& field, const std::string& help,
                          std::vector<std::string> choices) {
  const std::string shown = help + (choices.empty() || help.find(choices.front()) != std::string::npos
                                        ? ""
                                        : ": " + joined(choices));
  Option& o = add(name, Kind::text, shown, field,
              [&field, name, choices](const std::vector<std::string>& v) {
                const std::string& value = single(name, v);
                if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end()) {
                  refuse(name, "'" + value + "' is not one of " + joined(choices));
                }
                field = value;
              });
  o.choices = std::move(choices);
  return o;
}

Option& OptionTable::flag(const std::string& name, bool& field, const std::string& help, bool negated) {
  return add(name, Kind::flag, help, "",
              [&field, name, negated](const std::vector<std::string>& v) {
                const std::string value = v.empty() ? "true" : single(name, v);
                if (value != "true" && value != "false") refuse(name, "'" + value + "' is not true or false");
                field = (value == "true") != negated;
              });
}

Option& OptionTable::numbers(const std::string& name, std::vector<double>& field, const std::string& help,
                             bool may_be_empty) {
  std::string defaults;
  for (double x : field) {
    if (!defaults.empty()) defaults += ' ';
    defaults += base::format_value(x);
  }
  // The default goes into the help: a list given without values means the empty list.
  const std::string shown = help + " (default: " + (defaults.empty() ? "none" : defaults) + ")";
  Option& o = add(name, Kind::numbers, shown, "",
              [&field, name, may_be_empty](const std::vector<std::string>& v) {
                std::vector<double> values;
                const bool none = v.empty() || (v.size() == 1 && v.front().empty());
                if (none && !may_be_empty) refuse(name, "needs at least one value");
                if (!none) {
                  for (const auto& text : v) values.push_back(parse_number(name, text));
                }
                field = std::move(values);
              });
  o.may_be_empty = may_be_empty;
  return o;
}

Option& OptionTable::positional(const std::string& name, std::string& field, const std::string& help) {
  Option& o = add(name, Kind::text, help, "",
              [&field, name](const std::vector<std::string>& v) { field = single(name, v); });
  o.positional = o.required = true;
  return o;
}

Option& OptionTable::positionals(const std::string& name, std::vector<std::string>& field, const std::string& help) {
  Option& o = add(name, Kind::texts, help, "",
              [&field, name](const std::vector<std::string>& v) {
                if (v.empty()) refuse(name, "needs at least one value");
                for (const auto& text : v) {
                  if (text.empty()) refuse(name, "empty value");
                }
                field = v;
              });
  o.positional = o.required = true;
  return o;
}

}  // namespace rheochaos::options

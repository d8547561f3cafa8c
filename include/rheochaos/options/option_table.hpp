#pragma once
// The named options of a run type — name, help, group, default, validation — bound to the fields
// of the request they fill. One table serves every face: the CLI builds its flags from it, a
// config file or a run's stored options set it by name, Python keywords could too. Values
// arrive as text, as typed; set() parses and checks them and throws std::invalid_argument
// naming the option and the value.
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace rheochaos::options {

enum class Kind {
  flag,     // no value; "true"/"false" from a config file
  integer,  // one whole number
  number,   // one finite number
  text,     // one non-empty string (optionally one of `choices`)
  numbers,  // a list of finite numbers
  texts,    // a list of non-empty strings (positional files)
};

struct Option {
  std::string name;  // long flag without dashes; also the config key (with '_') and Python keyword
  std::string help;
  std::string group;
  Kind kind = Kind::text;
  std::vector<std::string> choices;  // text: the allowed values (empty: any)
  std::string shown_default;         // for help texts; empty: none shown
  bool positional = false, required = false;
  bool may_be_empty = false;  // lists: given without values means the empty list
  std::function<void(const std::vector<std::string>&)> assign;
  // Set by OptionTable::set: whether the option was given and its values as given (what a run
  // stores so that a resume takes them back).
  bool given = false;
  std::vector<std::string> given_values;
};

class OptionTable {
 public:
  // Options added from now on belong to this group (help sections).
  void group(std::string name) { group_ = std::move(name); }

  Option& number(const std::string& name, double& field, const std::string& help);
  // Unset (std::nullopt) until given; no default shown.
  Option& number(const std::string& name, std::optional<double>& field, const std::string& help);
  template <class Int>
  Option& integer(const std::string& name, Int& field, const std::string& help);
  Option& text(const std::string& name, std::string& field, const std::string& help,
               std::vector<std::string> choices = {});
  // Given: `field` = true (false with `negated`, e.g. "no-plot" clearing `plot`).
  Option& flag(const std::string& name, bool& field, const std::string& help, bool negated = false);
  Option& numbers(const std::string& name, std::vector<double>& field, const std::string& help,
                  bool may_be_empty = false);
  Option& positional(const std::string& name, std::string& field, const std::string& help);
  Option& positionals(const std::string& name, std::vector<std::string>& field, const std::string& help);

  // Parses and assigns `values` (one element for scalars; for flags "true" or "false"; for
  // lists one per element, or a single "" meaning "given without values"). Throws
  // std::invalid_argument "--NAME: ..." naming the offending value.
  void set(const std::string& name, const std::vector<std::string>& values);

  [[nodiscard]] const std::vector<Option>& options() const { return options_; }
  [[nodiscard]] const Option* find(const std::string& name) const;
  [[nodiscard]] bool given(const std::string& name) const;

 private:
  // The reference is valid until the next option is added.
  Option& add(const std::string& name, Kind kind, const std::string& help, const std::string& shown,
              std::function<void(const std::vector<std::string>&)> assign);
  std::vector<Option> options_;
  std::string group_ = "Options";  // "": hidden from the help (test hooks)
};

namespace detail {
// The one value of a scalar option; throws for none, several or an empty one.
const std::string& single_value(const std::string& name, const std::vector<std::string>& values);
long long parse_signed(const std::string& name, const std::string& text, long long min, long long max);
unsigned long long parse_unsigned(const std::string& name, const std::string& text, unsigned long long max);
}  // namespace detail

template <class Int>
Option& OptionTable::integer(const std::string& name, Int& field, const std::string& help) {
  return add(name, Kind::integer, help, std::to_string(field), [&field, name](const std::vector<std::string>& values) {
    const std::string& text = detail::single_value(name, values);
    using limits = std::numeric_limits<Int>;
    if constexpr (std::is_signed_v<Int>) {
      field = static_cast<Int>(detail::parse_signed(name, text, limits::min(), limits::max()));
    } else {
      field = static_cast<Int>(detail::parse_unsigned(name, text, limits::max()));
    }
  });
}

}  // namespace rheochaos::options

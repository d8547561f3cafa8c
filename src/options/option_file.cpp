#include "rheochaos/options/option_file.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::options {
namespace {

bool is_list(const Option& o) { return o.kind == Kind::numbers || o.kind == Kind::texts; }
bool is_numeric(const Option& o) { return o.kind == Kind::integer || o.kind == Kind::number || o.kind == Kind::numbers; }

// A TOML value as a user wrote it, for messages.
std::string toml_text(const toml::node& node) {
  std::ostringstream out;
  node.visit([&out](const auto& value) { out << value; });
  return out.str();
}

toml::table parse(const std::string& text, const std::string& source) {
  try {
    return toml::parse(text);
  } catch (const toml::parse_error& error) {
    std::ostringstream message;
    message << source << ": malformed TOML at line " << error.source().begin.line << ", column "
            << error.source().begin.column << ": " << error.description();
    throw std::invalid_argument(message.str());
  }
}

// The option input of one TOML scalar, if its type fits the option.
std::string config_input(const Option& option, const toml::node& node, const std::string& where) {
  const auto wrong = [&](const char* wanted) {
    return std::invalid_argument(where + " must be " + wanted + ", not " + toml_text(node));
  };
  if (option.kind == Kind::flag) {
    const auto* b = node.as_boolean();
    if (!b) throw wrong("true or false");
    return b->get() ? "true" : "false";
  }
  if (is_numeric(option)) {
    if (const auto* i = node.as_integer()) return std::to_string(i->get());
    if (const auto* f = node.as_floating_point()) return base::format_value(f->get());
    throw wrong("a number");
  }
  const auto* s = node.as_string();
  if (!s) throw wrong("a string");
  if (s->get().empty()) throw std::invalid_argument(where + " is an empty string");
  return s->get();
}

std::vector<std::string> config_inputs(const Option& option, const toml::node& node, const std::string& where) {
  const auto* array = node.as_array();
  if (!array) return {config_input(option, node, where)};
  if (!is_list(option)) throw std::invalid_argument(where + " takes one value, not the list " + toml_text(node));
  if (array->empty() && !option.may_be_empty) {
    throw std::invalid_argument(where + " needs at least one value, not an empty list");
  }
  std::vector<std::string> inputs;
  if (array->empty()) inputs.emplace_back();  // as on the command line: the option without values
  for (const auto& element : *array) inputs.push_back(config_input(option, element, where));
  return inputs;
}

void apply_table(OptionTable& table, const toml::table& toml, const std::string& source, std::set<std::string>& seen) {
  for (auto&& [raw_key, node] : toml) {
    std::string name(raw_key.str());
    std::replace(name.begin(), name.end(), '_', '-');
    const std::string where = source + ": key '" + std::string(raw_key.str()) + "'";
    const Option* option = table.find(name);
    if (option && (option->positional || name == "config")) option = nullptr;
    if (const auto* sub = node.as_table()) {
      if (option) throw std::invalid_argument(where + " must be a value, not a table");
      apply_table(table, *sub, source, seen);
      continue;
    }
    if (option == nullptr) throw std::invalid_argument(source + ": unknown key '" + name + "'");
    if (!seen.insert(name).second) throw std::invalid_argument(where + " given twice");
    if (option->given) continue;  // given on the command line
    const auto inputs = config_inputs(*option, node, where);
    try {
      table.set(name, inputs);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
  }
}

}  // namespace

void apply_config_text(OptionTable& table, const std::string& toml_text, const std::string& source) {
  std::set<std::string> seen;
  apply_table(table, parse(toml_text, source), source, seen);
}

void apply_config_file(OptionTable& table, const std::filesystem::path& path) {
  std::ifstream input(path);
  if (!input) throw std::invalid_argument("cannot read config file '" + path.string() + "'");
  std::stringstream buffer;
  buffer << input.rdbuf();
  apply_config_text(table, buffer.str(), path.string());
}

std::string given_options(const OptionTable& table, const std::vector<std::string>& excluded) {
  toml::table out;
  for (const auto& o : table.options()) {
    if (!o.given || o.name == "config") continue;
    if (std::find(excluded.begin(), excluded.end(), o.name) != excluded.end()) continue;
    toml::array values;  // as given, whatever the option's type: re-applied as if typed again
    for (const auto& v : o.given_values) values.push_back(v);
    out.insert(o.name, std::move(values));
  }
  std::ostringstream text;
  text << out;
  return text.str();
}

void apply_given_options(OptionTable& table, const std::string& toml_text, const std::string& source) {
  for (auto&& [key, node] : parse(toml_text, source)) {
    const std::string name(key.str());
    const Option* option = table.find(name);
    const auto* array = node.as_array();
    if (option == nullptr || array == nullptr) throw std::invalid_argument(source + ": unknown option '" + name + "'");
    if (option->given) continue;  // given now
    std::vector<std::string> values;
    for (const auto& element : *array) values.push_back(element.value_or(std::string()));
    try {
      table.set(name, values);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(source + ": " + e.what());
    }
  }
}

}  // namespace rheochaos::options

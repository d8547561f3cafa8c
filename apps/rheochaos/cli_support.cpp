#include "cli_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/output_directory.hpp"
#include "rheochaos/version.hpp"

namespace rheochaos::cli {
namespace {

bool is_flag(const CLI::Option& option) { return option.get_expected_max() == 0; }
bool is_list(const CLI::Option& option) { return option.get_expected_max() > 1; }
bool is_numeric(const CLI::Option& option) {
  const std::string type = option.get_type_name();
  return type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0;
}

// A TOML value as a user wrote it, for messages.
std::string toml_text(const toml::node& node) {
  std::ostringstream out;
  node.visit([&out](const auto& value) { out << value; });
  return out.str();
}

// The option input of one TOML scalar, if its type fits the option.
std::string config_input(const CLI::Option& option, const toml::node& node, const std::string& where) {
  const auto wrong = [&](const char* wanted) {
    return CLI::ConversionError(where + " must be " + wanted + ", not " + toml_text(node));
  };
  if (is_flag(option)) {
    const auto* b = node.as_boolean();
    if (!b) throw wrong("true or false");
    return option.get_flag_value(option.get_name(false, true), b->get() ? "true" : "false");
  }
  if (is_numeric(option)) {
    if (const auto* i = node.as_integer()) return std::to_string(i->get());
    if (const auto* f = node.as_floating_point()) return base::format_value(f->get());
    throw wrong("a number");
  }
  const auto* s = node.as_string();
  if (!s) throw wrong("a string");
  if (s->get().empty()) throw CLI::ConversionError(where + " is an empty string");
  return s->get();
}

std::vector<std::string> config_inputs(const CLI::Option& option, const toml::node& node, const std::string& where) {
  const auto* array = node.as_array();
  if (!array) return {config_input(option, node, where)};
  if (!is_list(option)) throw CLI::ConversionError(where + " takes one value, not the list " + toml_text(node));
  if (array->empty() && option.get_expected_min() > 0) {
    throw CLI::ConversionError(where + " needs at least one value, not an empty list");
  }
  std::vector<std::string> inputs;
  if (array->empty()) inputs.emplace_back();  // as on the command line: the option without values
  for (const auto& element : *array) inputs.push_back(config_input(option, element, where));
  return inputs;
}

// Sets the options named by the keys of `table` (and of its sub-tables, which only group keys).
void apply_table(CLI::App& app, const toml::table& table, const std::string& path, std::set<std::string>& seen) {
  for (auto&& [raw_key, node] : table) {
    std::string name(raw_key.str());
    for (char& ch : name) ch = ch == '_' ? '-' : ch;
    const std::string where = path + ": key '" + std::string(raw_key.str()) + "'";
    CLI::Option* option = app.get_option_no_throw("--" + name);
    if (const auto* sub = node.as_table()) {
      if (option) throw CLI::ConversionError(where + " must be a value, not a table");
      apply_table(app, *sub, path, seen);
      continue;
    }
    if (option == nullptr || name == "config" || name == "help") {
      throw CLI::ConfigError(path + ": unknown key '" + name + "' for '" + app.get_name() + "'");
    }
    if (!seen.insert(name).second) throw CLI::ConfigError(where + " given twice");
    if (option->count() > 0) continue;  // given on the command line
    const auto inputs = config_inputs(*option, node, where);
    try {
      option->add_result(inputs);
      option->run_callback();
    } catch (const CLI::ParseError& e) {
      throw CLI::ConversionError(where + ": " + e.what());
    }
  }
}

void reject_empty_values(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (is_flag(*option) || option->get_expected_min() == 0) continue;
    for (const auto& value : option->results()) {
      if (value.empty()) throw CLI::ValidationError(option->get_name() + ": empty value");
    }
  }
}

}  // namespace

void check_values_and_apply_config(CLI::App& app) {
  reject_empty_values(app);
  const CLI::Option* config = app.get_option_no_throw("--config");
  if (config == nullptr || config->count() == 0) return;
  const std::string path = config->as<std::string>();
  std::ifstream input(path);
  if (!input) throw CLI::FileError("cannot read config file '" + path + "'");
  std::stringstream buffer;
  buffer << input.rdbuf();
  toml::table table;
  try {
    table = toml::parse(buffer.str());
  } catch (const toml::parse_error& error) {
    std::ostringstream message;
    message << path << ": malformed TOML at line " << error.source().begin.line << ", column "
            << error.source().begin.column << ": " << error.description();
    throw CLI::ConfigError(message.str());
  }
  std::set<std::string> seen;
  apply_table(app, table, path, seen);
}

const CLI::Validator Finite(
    [](std::string& text) -> std::string {
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0') return {};  // CLI11 reports non-numbers itself
      if (!std::isfinite(value)) return "value " + text + " is not a finite number";
      return {};
    },
    "FINITE");

void add_options(CLI::App& app, const options::OptionTable& table) {
  using options::Kind;
  for (const auto& o : table.options()) {
    const std::string name = o.name;
    CLI::Option* option = nullptr;
    if (o.kind == Kind::flag) {
      const auto given = [&table, name](std::int64_t count) { table.set(name, {count > 0 ? "true" : "false"}); };
      option = app.add_flag_function("--" + name, given, o.help);
    } else {
      const auto given = [&table, name](const CLI::results_t& values) { return table.set(name, values), true; };
      option = app.add_option(o.positional ? name : "--" + name, given, o.help)->default_str(o.shown_default);
      option->type_name(o.kind == Kind::integer ? "INT" : o.kind == Kind::number || o.kind == Kind::numbers ? "FLOAT" : "TEXT");
      if (o.kind == Kind::numbers || o.kind == Kind::texts) {
        option->expected(o.may_be_empty ? 0 : 1, CLI::detail::expected_max_vector_size)->allow_extra_args(true);
      } else {
        option->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
      }
    }
    option->group(o.group)->required(o.required);
  }
}

std::string given_options(const CLI::App& app, const std::vector<std::string>& excluded) {
  toml::table table;
  for (const CLI::Option* option : app.get_options()) {
    const std::string name = option->get_single_name();
    if (option->count() == 0 || name.empty() || name == "help" || name == "config") continue;
    if (std::find(excluded.begin(), excluded.end(), name) != excluded.end()) continue;
    toml::array inputs;  // as given, whatever the option's type: re-applied as if typed again
    const auto& results = option->results();
    if (option->get_expected_max() > 1) {
      for (const auto& r : results) inputs.push_back(r);
    } else if (!results.empty()) {
      inputs.push_back(results.back());
    }
    table.insert(name, std::move(inputs));
  }
  std::ostringstream out;
  out << table;
  return out.str();
}

void apply_given_options(CLI::App& app, const std::string& toml_text, const std::string& source) {
  toml::table table;
  try {
    table = toml::parse(toml_text);
  } catch (const toml::parse_error& error) {
    throw std::invalid_argument(source + ": malformed: " + std::string(error.description()));
  }
  for (auto&& [key, node] : table) {
    const std::string name(key.str());
    CLI::Option* option = app.get_option_no_throw("--" + name);
    const auto* array = node.as_array();
    if (option == nullptr || array == nullptr) throw std::invalid_argument(source + ": unknown option '" + name + "'");
    if (option->count() > 0) continue;  // given now
    std::vector<std::string> inputs;
    for (const auto& element : *array) inputs.push_back(element.value_or(std::string()));
    try {
      option->add_result(inputs);
      option->run_callback();
    } catch (const CLI::ParseError& e) {
      throw std::invalid_argument(source + ": --" + name + ": " + e.what());
    }
  }
}

void add_common_options(CLI::App& app, CommonOptions& options) {
  app.add_option("--config", options.config_file,
                 "TOML file of option values (keys are the long flag names; flags override it)")
      ->check(CLI::ExistingFile);
  app.add_flag("--json", options.json, "Print a machine-readable JSON object instead of text");
  app.add_option("--output", options.output_dir, "Write result files (CSV, PNG) into this directory");
}

std::filesystem::path prepare_output_dir(const std::string& dir) { return io::create_output_directory(dir); }

void print_json(const nlohmann::json& value) { std::cout << value.dump(2) << '\n'; }

void write_json_file(const std::filesystem::path& path, const nlohmann::json& value) {
  std::ofstream out(path);
  out << value.dump(2) << '\n';
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

void report_stop(const std::string& when, const std::optional<std::filesystem::path>& checkpoint) {
  std::cerr << "rheochaos: stopped " << when << "; "
            << (checkpoint ? "checkpoint written to " + checkpoint->string() + " (continue with --resume)"
                           : "no --output: no checkpoint")
            << '\n';
}

int print_result(const CommonOptions& common, const nlohmann::json& json, const std::string& text) {
  if (common.json) {
    print_json(json);
  } else {
    std::cout << text;
  }
  return 0;
}

bool render_figure(const std::string& script, const std::filesystem::path& results_dir) {
  const char* python_env = std::getenv("RHEOCHAOS_PYTHON");
  std::string python = python_env ? python_env : "";
  if (python.empty()) python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const char* plot_dir_env = std::getenv("RHEOCHAOS_PLOT_DIR");
  const std::filesystem::path plot_dir =
      plot_dir_env ? std::filesystem::path(plot_dir_env)
                   : std::filesystem::path(build_info::source_dir) / "python" / "rheochaos_plot";
  const auto script_path = plot_dir / script;
  if (!std::filesystem::exists(script_path)) {
    std::cerr << "rheochaos: warning: plotting script " << script_path << " not found; no PNG made\n";
    return false;
  }
  const auto quote = [](const std::string& s) {
    std::string out = "'";
    for (char ch : s) out += (ch == '\'') ? std::string("'\\''") : std::string(1, ch);
    return out + "'";
  };
  const std::string command = quote(python) + " " + quote(script_path.string()) + " " +
                              quote(results_dir.string());
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::cerr << "rheochaos: warning: figure script failed (" << command
              << "); the CSV files are complete\n";
    return false;
  }
  return true;
}

}  // namespace rheochaos::cli

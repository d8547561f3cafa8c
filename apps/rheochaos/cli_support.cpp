#include "cli_support.hpp"

#include <cstdlib>
#include <fstream>
#include <iostream>

#include "rheochaos/io/output_directory.hpp"
#include "rheochaos/version.hpp"

namespace rheochaos::cli {

void add_options(CLI::App& app, options::OptionTable& table) {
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

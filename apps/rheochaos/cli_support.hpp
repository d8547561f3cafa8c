#pragma once
// Shared plumbing of the rheochaos subcommands: the command tree, the binding of the library's
// option tables to CLI11, JSON printing and figure rendering. Only the apps parse argv.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/options/common_options.hpp"
#include "rheochaos/options/option_table.hpp"
#include "rheochaos/reports/json_values.hpp"

namespace rheochaos::cli {

// A subcommand, its options (a library table: config files and stored options set it by name)
// and what running it does (returns the process exit code).
struct Command {
  CLI::App* app = nullptr;
  options::OptionTable* table = nullptr;
  std::function<int()> run;
};
using Registry = std::vector<Command>;

// Exit codes: 0 success, 1 a computation failed, 2 bad input (usage, values, config).
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_failure = 1;

// The whole command line: parse, apply --config, run the selected command. Every exception
// ends as one line "rheochaos: error: …" on stderr and exit 1 or 2 (main() is this).
int run_cli(int argc, char** argv);
// A top-level command: its name and the function that adds it, with its subcommands, to the tree.
struct TopLevelCommand {
  const char* name;
  void (*add)(CLI::App& app, Registry& registry);
};
// Every top-level command, in the order `rheochaos --help` lists them. run_cli adds only the one
// named on the command line (adding all ~300 options costs more than most bad-input runs: CLI11
// compares each new option with every earlier one), and all of them for --help or no command.
const std::vector<TopLevelCommand>& top_level_commands();
// Adds every subcommand to `app` (run_cli's tree for --help; tests walk it).
void register_commands(CLI::App& app, Registry& registry);

using CommonOptions = options::CommonRequest;

// Adds every option of a library table (the table and the fields it binds must outlive `app`):
// scalars take the last value given, lists accumulate ("--length 2 5" or "--length 2 --length 5").
void add_options(CLI::App& app, options::OptionTable& table);

// The options of a command whose flags are one request's table: the flags every command has,
// the request, and the table that binds both to their names.
template <class Request>
struct TableOptions {
  CommonOptions common;
  Request request;
  options::OptionTable table;
};

// Adds subcommand `name` to `parent` with the common options and those `add_request_options`
// binds to its request; selecting it calls run(options), which returns the exit code. Returns
// the subcommand.
template <class Request, class Run>
CLI::App* add_table_command(CLI::App& parent, Registry& registry, const std::string& name, const std::string& what,
                            void (*add_request_options)(options::OptionTable&, Request&), Run run) {
  auto o = std::make_shared<TableOptions<Request>>();
  auto* sub = parent.add_subcommand(name, what);
  options::add_common_options(o->table, o->common);
  add_request_options(o->table, o->request);
  add_options(*sub, o->table);
  registry.push_back({sub, &o->table, [o, run] { return run(*o); }});
  return sub;
}

// Creates the directory if needed; throws std::runtime_error naming it if impossible.
std::filesystem::path prepare_output_dir(const std::string& dir);

void print_json(const nlohmann::json& value);
// `value` as indented JSON into the file at `path` (a command's summary.json, fit.json, …).
void write_json_file(const std::filesystem::path& path, const nlohmann::json& value);
// "rheochaos: stopped WHEN; checkpoint written to FILE (continue with --resume)" on stderr, or
// "no --output: no checkpoint".
void report_stop(const std::string& when, const std::optional<std::filesystem::path>& checkpoint);
// The result of a command: `json` with --json, else `text`, on stdout; returns 0.
int print_result(const CommonOptions& common, const nlohmann::json& json, const std::string& text);
using reports::number_or_null;

// Runs python/rheochaos_plot/<script> on a results directory with Debian's python3 (override
// with RHEOCHAOS_PYTHON). Returns false, with a warning on stderr, if the figure could not be
// made; the CSV data are complete either way.
bool render_figure(const std::string& script, const std::filesystem::path& results_dir);

}  // namespace rheochaos::cli

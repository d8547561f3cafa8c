#pragma once
// Shared plumbing of the rheochaos subcommands: the command tree, TOML config files, validators,
// list options, output directories, JSON printing and figure rendering. Only the apps parse text.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/options/option_table.hpp"
#include "rheochaos/reports/json_values.hpp"

namespace rheochaos::cli {

// A subcommand and what running it does (returns the process exit code).
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};
using Registry = std::vector<Command>;

// Exit codes: 0 success, 1 a computation failed, 2 bad input (usage, values, config).
inline constexpr int exit_bad_input = 2;
inline constexpr int exit_failure = 1;

// The whole command line: parse, apply --config, run the selected command. Every exception
// ends as one line "rheochaos: error: …" on stderr and exit 1 or 2 (main() is this).
int run_cli(int argc, char** argv);
// Adds every subcommand to `app` (run_cli's tree; tests walk it).
void register_commands(CLI::App& app, Registry& registry);

// After parsing: an option given an empty value on the command line ("--phi ''") is bad input
// (CLI11 would read it as 0 or as the default); then the --config file of the selected
// subcommand: each key sets the option of that name unless the command line gave it (flags
// override the file), through the option's own conversion and validators. TOML types must fit
// the option: numbers for numeric options, strings for text, booleans for flags, arrays only
// for list options (an empty array only where the list may be empty); empty strings, tables
// named like an option, unknown keys, keys given twice, malformed TOML and unreadable files
// throw CLI::ParseError subclasses with a one-line message naming the file and key.
void check_values_and_apply_config(CLI::App& app);

// The options of a parsed subcommand that were given (command line or config file), except
// `excluded` (long names without dashes), as TOML text: stored with a run so that a resume takes
// them back with apply_given_options (which, like a config file, sets only options not given
// now; std::invalid_argument naming `source` if the text does not fit the command).
[[nodiscard]] std::string given_options(const CLI::App& app, const std::vector<std::string>& excluded);
void apply_given_options(CLI::App& app, const std::string& toml_text, const std::string& source);

// Adds --config FILE, --json and --output DIR to a subcommand.
struct CommonOptions {
  std::string config_file;
  bool json = false;
  std::string output_dir;
};
void add_common_options(CLI::App& app, CommonOptions& options);

// Rejects NaN and ±inf with a message naming the value.
extern const CLI::Validator Finite;

// Adds every option of a library table (the table and the fields it binds must outlive `app`):
// scalars take the last value given, lists accumulate ("--length 2 5" or "--length 2 --length 5").
void add_options(CLI::App& app, const options::OptionTable& table);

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

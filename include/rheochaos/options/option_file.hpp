#pragma once
// Option values in TOML: a config file a user writes, and the options a run stores so that a
// resume takes them back. Both set only options not given already (given values win: the
// command line over a config file, the resume's flags over the stored ones).
#include <filesystem>
#include <string>
#include <vector>

#include "rheochaos/options/option_table.hpp"

namespace rheochaos::options {

// Keys are option names ('_' may stand for '-'); sub-tables only group keys. TOML types must fit
// the option: numbers for numeric options, strings for text, booleans for flags, arrays only for
// lists (an empty array only where the list may be empty). Empty strings, tables named like an
// option, unknown keys (positional arguments and `config` are not keys), keys given twice and
// malformed TOML throw std::invalid_argument naming `source` and the key.
void apply_config_text(OptionTable& table, const std::string& toml_text, const std::string& source);
// As apply_config_text on the file's contents; an unreadable file is std::invalid_argument too.
void apply_config_file(OptionTable& table, const std::filesystem::path& path);

// The given options except `excluded`, each as the array of its values as typed.
[[nodiscard]] std::string given_options(const OptionTable& table, const std::vector<std::string>& excluded);
// Sets the options of given_options text that are not given now; std::invalid_argument naming
// `source` for text that does not fit the table.
void apply_given_options(OptionTable& table, const std::string& toml_text, const std::string& source);

}  // namespace rheochaos::options

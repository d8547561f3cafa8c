#pragma once
// Reads a whitespace- or comma-separated numeric table ('#' comments, an optional header row
// of names) — e.g. a fitted (φ, a) table or an initial profile.
#include <filesystem>
#include <string>
#include <vector>

namespace rheochaos::io {

struct NumericTable {
  std::vector<std::string> names;            // header names, or empty
  std::vector<std::vector<double>> columns;  // columns[j][i]: row i of column j
};

// Throws std::runtime_error naming the file and line on unreadable files, ragged rows or
// non-numeric entries.
[[nodiscard]] NumericTable read_numeric_table(const std::filesystem::path& path);

}  // namespace rheochaos::io

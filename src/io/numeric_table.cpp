#include "rheochaos/io/numeric_table.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rheochaos::io {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::string normalised = line;
  for (char& ch : normalised) {
    if (ch == ',' || ch == '\t' || ch == ';') ch = ' ';
  }
  std::istringstream in(normalised);
  std::vector<std::string> fields;
  for (std::string field; in >> field;) fields.push_back(field);
  return fields;
}

bool parse_double(const std::string& text, double& value) {
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

}  // namespace

NumericTable read_numeric_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read table file '" + path.string() + "'");
  NumericTable table;
  std::string line;
  int line_number = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++line_number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    std::vector<double> values(fields.size());
    bool numeric = true;
    for (std::size_t j = 0; j < fields.size(); ++j) numeric = numeric && parse_double(fields[j], values[j]);
    const auto where = path.string() + ":" + std::to_string(line_number);
    if (!numeric) {
      if (first_content) {
        table.names = fields;
        table.columns.resize(fields.size());
        first_content = false;
        continue;
      }
      throw std::runtime_error(where + ": non-numeric entry in '" + line + "'");
    }
    if (first_content) {
      table.columns.resize(values.size());
      first_content = false;
    }
    if (values.size() != table.columns.size()) {
      throw std::runtime_error(where + ": " + std::to_string(values.size()) + " columns, expected " +
                               std::to_string(table.columns.size()));
    }
    for (std::size_t j = 0; j < values.size(); ++j) table.columns[j].push_back(values[j]);
  }
  if (table.columns.empty() || table.columns[0].empty()) {
    throw std::runtime_error("table file '" + path.string() + "' has no numeric rows");
  }
  return table;
}

}  // namespace rheochaos::io

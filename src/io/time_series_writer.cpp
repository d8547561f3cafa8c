#include "rheochaos/io/time_series_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::io {
namespace {

std::vector<double> to_values(const TimeSeriesRow& r) {
  return {r.t, r.mean_gdot, r.wall_velocity, r.sigma_min, r.sigma_max, r.gdot_min, r.gdot_max,
          r.steps, r.rhs_evals, r.jac_evals};
}

TimeSeriesRow from_values(const std::vector<double>& v) {
  TimeSeriesRow r;
  r.t = v[0];
  r.mean_gdot = v[1];
  r.wall_velocity = v[2];
  r.sigma_min = v[3];
  r.sigma_max = v[4];
  r.gdot_min = v[5];
  r.gdot_max = v[6];
  r.steps = v[7];
  r.rhs_evals = v[8];
  r.jac_evals = v[9];
  return r;
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool parse_double(const std::string& text, double& value) {
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && result.ec == std::errc() && result.ptr == text.data() + text.size();
}

struct Parsed {
  Metadata metadata;
  std::vector<std::vector<double>> rows;  // values of the requested columns, in their order
};

// Reads metadata, header and the `columns` of every row (in any column order; each must be
// there). A final line that is incomplete (no newline, or not parseable: a run killed
// mid-write) is dropped; a malformed line before it is an error.
Parsed parse(const std::filesystem::path& path, const std::vector<std::string>& columns) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read time series '" + path.string() + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<std::string> lines;
  std::vector<bool> terminated;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      terminated.push_back(false);
      break;
    }
    lines.push_back(text.substr(start, end - start));
    terminated.push_back(true);
    start = end + 1;
  }
  Parsed parsed;
  std::vector<std::size_t> column_of;  // position of each requested column in the file
  bool have_header = false;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    const auto& line = lines[n];
    const auto where = path.string() + ":" + std::to_string(n + 1);
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(": ");
      if (colon != std::string::npos && line.size() > 2) {
        parsed.metadata.emplace_back(line.substr(2, colon - 2), line.substr(colon + 2));
      }
      continue;
    }
    const auto fields = split_commas(line);
    if (!have_header) {
      if (!terminated[n]) break;  // killed while writing the header: no rows
      have_header = true;
      for (const auto& name : columns) {
        const auto found = std::find(fields.begin(), fields.end(), name);
        if (found == fields.end()) {
          throw std::runtime_error("'" + path.string() + "' is not a time series of this kind: no column '" + name + "'");
        }
        column_of.push_back(static_cast<std::size_t>(found - fields.begin()));
      }
      continue;
    }
    std::vector<double> values(columns.size());
    bool ok = true;
    for (std::size_t k = 0; ok && k < columns.size(); ++k) {
      ok = column_of[k] < fields.size() && parse_double(fields[column_of[k]], values[k]);
    }
    const bool last = n + 1 == lines.size() || (n + 2 == lines.size() && lines[n + 1].empty());
    if (!ok || !terminated[n]) {
      if (last) break;  // torn final row
      throw std::runtime_error(where + ": malformed time-series row '" + line + "'");
    }
    parsed.rows.push_back(std::move(values));
  }
  if (!have_header) throw std::runtime_error("'" + path.string() + "' is not a time series: no header row");
  return parsed;
}

std::vector<std::string> with_extra(std::vector<std::string> extra) {
  auto columns = time_series_columns();
  columns.insert(columns.end(), extra.begin(), extra.end());
  return columns;
}

}  // namespace

const std::vector<std::string>& time_series_columns() {
  static const std::vector<std::string> columns{"t",        "mean_gdot", "wall_velocity", "sigma_min",
                                                "sigma_max", "gdot_min", "gdot_max",      "steps",
                                                "rhs_evals", "jac_evals"};
  return columns;
}

TimeSeriesWriter::TimeSeriesWriter(std::filesystem::path path, std::unique_ptr<CsvWriter> csv, std::size_t rows,
                                   std::size_t extra_columns)
    : path_(std::move(path)), csv_(std::move(csv)), rows_(rows), extra_columns_(extra_columns) {}

TimeSeriesWriter::TimeSeriesWriter(const std::filesystem::path& path, const Metadata& metadata,
                                   std::vector<std::string> extra_columns)
    : path_(path), extra_columns_(extra_columns.size()) {
  csv_ = std::make_unique<CsvWriter>(path, with_extra(std::move(extra_columns)), metadata);
}

TimeSeriesWriter TimeSeriesWriter::resume(const std::filesystem::path& path, double t_keep,
                                          std::vector<TimeSeriesRow>* kept, std::vector<std::string> extra_columns) {
  if (!std::filesystem::exists(path)) throw std::runtime_error("time series '" + path.string() + "' does not exist");
  const std::size_t extra = extra_columns.size();
  const auto columns = with_extra(std::move(extra_columns));
  auto parsed = parse(path, columns);
  std::vector<std::vector<double>> rows;
  for (auto& row : parsed.rows) {
    if (!(row[0] <= t_keep)) break;
    rows.push_back(std::move(row));
  }
  parsed.metadata.emplace_back("resumed_at_t", base::format_value(t_keep));
  auto temporary = path;
  temporary += ".tmp-" + std::to_string(::getpid());
  std::unique_ptr<CsvWriter> csv;
  try {
    csv = std::make_unique<CsvWriter>(temporary, columns, parsed.metadata);
    for (const auto& row : rows) csv->write_row(row);
    // The open stream follows the file through the rename: later rows land in `path`.
    std::filesystem::rename(temporary, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  if (kept) {
    kept->clear();
    for (const auto& row : rows) kept->push_back(from_values(row));
  }
  return TimeSeriesWriter(path, std::move(csv), rows.size(), extra);
}

void TimeSeriesWriter::write(const TimeSeriesRow& row, std::span<const double> extra) {
  if (extra.size() != extra_columns_) {
    throw std::logic_error(path_.string() + ": " + std::to_string(extra.size()) + " extra values for " +
                           std::to_string(extra_columns_) + " extra columns");
  }
  auto values = to_values(row);
  values.insert(values.end(), extra.begin(), extra.end());
  csv_->write_row(values);
  ++rows_;
}

std::vector<TimeSeriesRow> read_time_series(const std::filesystem::path& path) {
  std::vector<TimeSeriesRow> rows;
  for (const auto& values : parse(path, time_series_columns()).rows) rows.push_back(from_values(values));
  return rows;
}

Metadata read_csv_metadata(const std::filesystem::path& path) { return parse(path, {}).metadata; }

}  // namespace rheochaos::io

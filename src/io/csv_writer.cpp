#include "rheochaos/io/csv_writer.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "rheochaos/version.hpp"

namespace rheochaos::io {
namespace {

void write_number(std::ofstream& out, double value) {
  if (std::isnan(value)) {
    out << "nan";
  } else {
    out << value;
  }
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
                     const Metadata& metadata)
    : path_(path), out_(path), columns_(columns.size()) {
  if (!out_) throw std::runtime_error("cannot write " + path.string());
  out_.precision(17);
  for (const auto& [key, value] : metadata) out_ << "# " << key << ": " << value << '\n';
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
  out_.flush();
}

void CsvWriter::check_width(std::size_t n) const {
  if (n != columns_) {
    throw std::logic_error(path_.string() + ": row of " + std::to_string(n) + " values for " +
                           std::to_string(columns_) + " columns");
  }
}

void CsvWriter::write_row(const std::vector<double>& values) {
  check_width(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out_ << ',';
    write_number(out_, values[i]);
  }
  out_ << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_.string() + " failed");
}

void CsvWriter::write_row(const std::vector<double>& values, const std::string& label) {
  check_width(values.size() + 1);
  for (double v : values) {
    write_number(out_, v);
    out_ << ',';
  }
  out_ << label << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_.string() + " failed");
}

Metadata provenance() {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return {{"rheochaos_version", build_info::version},
          {"git", build_info::git_describe},
          {"compiler", build_info::compiler},
          {"created", stamp}};
}

}  // namespace rheochaos::io

#pragma once
// Comma-separated tables with a commented metadata header ("# key: value"), readable by
// numpy.genfromtxt/loadtxt(comments='#') and pandas.read_csv(comment='#'). Rows are flushed as
// they are written, so a long run's table is usable while it grows. Missing values are "nan".
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace rheochaos::io {

using Metadata = std::vector<std::pair<std::string, std::string>>;

class CsvWriter {
 public:
  // Creates (truncates) the file; throws std::runtime_error naming the path if it cannot.
  CsvWriter(const std::filesystem::path& path, const std::vector<std::string>& columns,
            const Metadata& metadata = {});
  void write_row(const std::vector<double>& values);
  // A row whose last column is text (e.g. a regime name).
  void write_row(const std::vector<double>& values, const std::string& label);
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void check_width(std::size_t n) const;
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t columns_;
};

// Standard metadata every output file carries: package version, git state, compiler, date.
[[nodiscard]] Metadata provenance();

}  // namespace rheochaos::io

#pragma once
// A CSV table that grows one row at a time and survives a kill (the file of a sweep): every row
// is appended and flushed as it is written, so a killed process loses at most the row it was
// writing. Reopened with Open::resume, the rows already there are read back — a torn last line
// (cut off by the kill: no newline at its end) is discarded and cut from the file — and the
// header's fingerprint must equal this table's (a table of other settings is refused).
// finalise() rewrites the file with every row sorted by its key (the integer in the first
// column), atomically (a temporary file renamed over it).
//
// Layout: "# format: <format>", "# fingerprint: <hex>", the metadata as "# key: value" lines,
// the column names, then one line per row. Cells are text and must not hold ',', '"' or a
// line break (sanitise_cell makes any text fit).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rheochaos/io/csv_writer.hpp"

namespace rheochaos::io {

// A resume refused because the file was written with other settings.
class FingerprintMismatch : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct RowLogHeader {
  std::string format;       // e.g. "rheochaos-sweep 1"
  std::string fingerprint;  // of everything that fixes the rows' values
  Metadata metadata;        // further "# key: value" lines (this writer's, also after a resume)
  std::vector<std::string> columns;
};

class RowLog {
 public:
  enum class Open {
    create,  // a new file; an existing one is refused (std::invalid_argument naming it)
    resume,  // read the existing file back (create it if there is none)
  };

  // Throws std::invalid_argument (FingerprintMismatch for other settings, naming the first few
  // name=value words of the metadata that differ, e.g. "max_time=2000 there, max_time=21 here";
  // another format or other
  // columns; an existing file with Open::create), std::runtime_error for a file that cannot be
  // read or written, or whose complete lines are not rows of this table (naming the line).
  RowLog(std::filesystem::path path, RowLogHeader header, Open mode);
  RowLog(const RowLog&) = delete;
  RowLog& operator=(const RowLog&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  // The rows read back on resume, by key.
  [[nodiscard]] std::size_t resumed_rows() const { return resumed_; }
  [[nodiscard]] bool discarded_torn_line() const { return torn_; }
  [[nodiscard]] bool contains(std::uint64_t key) const { return rows_.count(key) != 0; }
  // Every row so far (read back and appended), by key.
  [[nodiscard]] const std::map<std::uint64_t, std::vector<std::string>>& rows() const { return rows_; }

  // Appends and flushes one row; its first cell is its key. std::invalid_argument for a wrong
  // cell count, a key already present, or a cell that needs sanitising; std::runtime_error if
  // the write fails.
  void append(const std::vector<std::string>& cells);
  // Rewrites the file: header, then every row in key order.
  void finalise();

  // Text made fit for a cell: ',' → ';', '"' → '\'', line breaks → ' '.
  [[nodiscard]] static std::string sanitise_cell(std::string_view text);
  // The key of a row's first cell; std::invalid_argument if it is not a non-negative integer.
  [[nodiscard]] static std::uint64_t parse_key(const std::string& cell);

 private:
  void write_header(std::ostream& out) const;
  void read_back();
  std::filesystem::path path_;
  RowLogHeader header_;
  std::map<std::uint64_t, std::vector<std::string>> rows_;
  std::size_t resumed_ = 0;
  bool torn_ = false;
  std::ofstream out_;
};

// Splits a line at ','. (No quoting: cells never hold ','.)
[[nodiscard]] std::vector<std::string> split_cells(std::string_view line);

}  // namespace rheochaos::io

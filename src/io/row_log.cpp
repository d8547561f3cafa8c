#include "rheochaos/io/row_log.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <system_error>
#include <utility>

namespace rheochaos::io {
namespace {

constexpr std::string_view format_key = "# format: ";
constexpr std::string_view fingerprint_key = "# fingerprint: ";

std::string join(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += cells[i];
  }
  return line;
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// The "name=value" words of a metadata value (settings are written as such words).
std::vector<std::string> assignments(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (char ch : text + " ") {
    if (ch == ' ' || ch == ';') {
      if (word.find('=') != std::string::npos) words.push_back(word);
      word.clear();
    } else {
      word += ch;
    }
  }
  return words;
}

// What differs between the stored metadata and this writer's, as "a=1 there, a=2 here" for
// name=value words, else the key; at most a few, e.g. "max_time=2000 there, max_time=21 here".
std::string differences(const Metadata& there, const Metadata& here) {
  std::vector<std::string> found;
  for (const auto& [key, value] : here) {
    const auto it = std::find_if(there.begin(), there.end(), [&](const auto& kv) { return kv.first == key; });
    if (key == "git" || key == "rheochaos_version") continue;  // provenance: not the settings
    if (it == there.end() || it->second == RowLog::sanitise_cell(value)) continue;
    const auto a = assignments(it->second), b = assignments(RowLog::sanitise_cell(value));
    bool named = false;
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
      if (a[i] != b[i]) {
        found.push_back(a[i] + " there, " + b[i] + " here");
        named = true;
      }
    }
    if (!named) found.push_back(key + " differs");
  }
  std::string text;
  for (std::size_t i = 0; i < std::min<std::size_t>(found.size(), 4); ++i) text += (i ? "; " : "") + found[i];
  if (found.size() > 4) text += "; …";
  return text;
}

}  // namespace

std::vector<std::string> split_cells(std::string_view line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    cells.emplace_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

std::string RowLog::sanitise_cell(std::string_view text) {
  std::string out(text);
  for (char& ch : out) {
    if (ch == ',') ch = ';';
    if (ch == '"') ch = '\'';
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  return out;
}

std::uint64_t RowLog::parse_key(const std::string& cell) {
  std::uint64_t key = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), key);
  if (ec != std::errc() || end != cell.data() + cell.size() || cell.empty()) {
    throw std::invalid_argument("row key '" + cell + "' is not a non-negative integer");
  }
  return key;
}

RowLog::RowLog(std::filesystem::path path, RowLogHeader header, Open mode)
    : path_(std::move(path)), header_(std::move(header)) {
  if (header_.columns.empty()) throw std::invalid_argument(path_.string() + ": a table needs columns");
  const bool exists = std::filesystem::exists(path_);
  if (exists && mode == Open::create) {
    throw std::invalid_argument(path_.string() + " already exists (resume it, or write elsewhere)");
  }
  if (exists) {
    read_back();
    out_.open(path_, std::ios::app | std::ios::binary);
  } else {
    out_.open(path_, std::ios::binary);
    if (out_) {
      write_header(out_);
      out_.flush();
    }
  }
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
}

void RowLog::write_header(std::ostream& out) const {
  out << format_key << header_.format << '\n' << fingerprint_key << header_.fingerprint << '\n';
  for (const auto& [key, value] : header_.metadata) out << "# " << key << ": " << sanitise_cell(value) << '\n';
  out << join(header_.columns) << '\n';
}

void RowLog::read_back() {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path_.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const std::string name = path_.string();

  std::size_t pos = 0, line_number = 0;
  std::size_t complete_end = 0;  // offset after the last complete line
  bool columns_seen = false;
  std::string format, fingerprint;
  Metadata stored;
  while (pos < text.size()) {
    const auto newline = text.find('\n', pos);
    ++line_number;
    if (newline == std::string::npos) {  // a torn last line: the writer was killed mid-row
      torn_ = true;
      break;
    }
    const std::string_view line(text.data() + pos, newline - pos);
    pos = newline + 1;
    complete_end = pos;
    if (!columns_seen && starts_with(line, "#")) {
      if (starts_with(line, format_key)) format = line.substr(format_key.size());
      if (starts_with(line, fingerprint_key)) {
        fingerprint = line.substr(fingerprint_key.size());
      } else if (!starts_with(line, format_key) && starts_with(line, "# ")) {
        const auto colon = line.find(": ");
        if (colon != std::string_view::npos) stored.emplace_back(line.substr(2, colon - 2), line.substr(colon + 2));
      }
      continue;
    }
    if (!columns_seen) {
      if (format != header_.format) {
        throw std::invalid_argument(name + " is not a table of format '" + header_.format + "' (found '" + format + "')");
      }
      if (fingerprint != header_.fingerprint) {
        const auto what = differences(stored, header_.metadata);
        throw FingerprintMismatch(name + " was written with other settings (" + (what.empty() ? "" : what + "; ") +
                                  "fingerprint " + fingerprint + ", these settings " + header_.fingerprint +
                                  "): give the same settings, or write elsewhere");
      }
      if (split_cells(line) != header_.columns) {
        throw std::invalid_argument(name + ": its columns '" + std::string(line) + "' are not '" + join(header_.columns) + "'");
      }
      columns_seen = true;
      continue;
    }
    auto cells = split_cells(line);
    const auto where = name + " line " + std::to_string(line_number);
    if (cells.size() != header_.columns.size()) {
      throw std::runtime_error(where + " has " + std::to_string(cells.size()) + " cells, not " +
                               std::to_string(header_.columns.size()));
    }
    std::uint64_t key = 0;
    try {
      key = parse_key(cells.front());
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(where + ": " + e.what());
    }
    if (!rows_.emplace(key, std::move(cells)).second) {
      throw std::runtime_error(where + ": row " + std::to_string(key) + " is there twice");
    }
  }
  if (!columns_seen) {
    // Killed before the header was complete: nothing of value, start the file again.
    if (!format.empty() && format != header_.format) {
      throw std::invalid_argument(name + " is not a table of format '" + header_.format + "'");
    }
    in.close();
    std::ofstream fresh(path_, std::ios::binary | std::ios::trunc);
    write_header(fresh);
    if (!fresh) throw std::runtime_error("cannot write " + name);
    return;
  }
  resumed_ = rows_.size();
  if (torn_) std::filesystem::resize_file(path_, complete_end);
}

void RowLog::append(const std::vector<std::string>& cells) {
  if (cells.size() != header_.columns.size()) {
    throw std::invalid_argument(path_.string() + ": row of " + std::to_string(cells.size()) + " cells for " +
                                std::to_string(header_.columns.size()) + " columns");
  }
  for (const auto& cell : cells) {
    if (cell != sanitise_cell(cell)) throw std::invalid_argument("cell '" + cell + "' holds ',', '\"' or a line break");
  }
  const auto key = parse_key(cells.front());
  if (rows_.count(key)) throw std::invalid_argument(path_.string() + ": row " + std::to_string(key) + " is already written");
  out_ << join(cells) << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("writing " + path_.string() + " failed");
  rows_.emplace(key, cells);
}

void RowLog::finalise() {
  auto temporary = path_;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    write_header(out);
    for (const auto& [key, cells] : rows_) out << join(cells) << '\n';
    out.flush();
    if (!out) throw std::runtime_error("writing " + temporary.string() + " failed");
  }
  out_.close();
  std::filesystem::rename(temporary, path_);
  out_.open(path_, std::ios::app | std::ios::binary);
  if (!out_) throw std::runtime_error("cannot write " + path_.string());
}

}  // namespace rheochaos::io

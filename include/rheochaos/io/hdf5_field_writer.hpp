#pragma once
// Space-time fields σ(y,t), w(y,t), γ̇(y,t) of a 1D run in one HDF5 file (format: notes/io-formats.md):
//   /y      (points)         grid, fixed
//   /t      (rows)           output times, extendible
//   /sigma, /w, /gdot (rows × points)  extendible, chunked along time
//   root attributes          the run's parameters plus provenance and library versions.
// Rows are appended one output time at a time and the file is flushed after each, so a run
// killed between appends leaves a file h5py can read with every complete row. The number of
// complete rows is len(/t): /t is extended last.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "rheochaos/io/attributes.hpp"

namespace rheochaos::io {

class Hdf5FieldWriter {
 public:
  // Creates (truncates) `path` with the grid `y` and empty time-dependent datasets; writes
  // `attributes` and provenance_attributes() on the root group. Throws std::runtime_error
  // naming the path if the file cannot be written, std::invalid_argument if y is empty.
  Hdf5FieldWriter(const std::filesystem::path& path, std::span<const double> y,
                  const Attributes& attributes);

  // Reopens an existing field file for appending on resume: rows with t > t_keep are dropped
  // (a row at exactly t_keep is kept). Throws std::runtime_error if the file is not a field
  // file or its grid does not have `points` points.
  [[nodiscard]] static Hdf5FieldWriter reopen(const std::filesystem::path& path, double t_keep,
                                              std::size_t points);

  Hdf5FieldWriter(Hdf5FieldWriter&&) noexcept;
  Hdf5FieldWriter& operator=(Hdf5FieldWriter&&) noexcept;
  Hdf5FieldWriter(const Hdf5FieldWriter&) = delete;
  Hdf5FieldWriter& operator=(const Hdf5FieldWriter&) = delete;
  ~Hdf5FieldWriter();

  // Appends one row and flushes the file. Each field must have points() values; t must not
  // be smaller than the previous row's (std::invalid_argument otherwise).
  void append(double t, std::span<const double> sigma, std::span<const double> w,
              std::span<const double> gdot);
  // Sets (or replaces) a root attribute, e.g. the final time of a finished run.
  void set_attribute(const Attribute& attribute);

  [[nodiscard]] std::size_t rows() const;
  [[nodiscard]] std::size_t points() const;
  [[nodiscard]] const std::filesystem::path& path() const;
  // Flushes and closes; throws if HDF5 reports an error. The destructor closes silently.
  void close();

 private:
  struct Impl;
  explicit Hdf5FieldWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A whole field file in memory (for tests, resume checks and small post-processing).
struct FieldFile {
  std::vector<double> y;
  std::vector<double> t;
  // Row-major, t.size() × y.size(): value at time row r, grid point i is [r * y.size() + i].
  std::vector<double> sigma, w, gdot;
  Attributes attributes;
  [[nodiscard]] std::size_t rows() const { return t.size(); }
  [[nodiscard]] std::size_t points() const { return y.size(); }
};

// Reads every complete row (len(/t)); throws std::runtime_error naming the file if it is
// unreadable or not a field file.
[[nodiscard]] FieldFile read_field_file(const std::filesystem::path& path);

}  // namespace rheochaos::io

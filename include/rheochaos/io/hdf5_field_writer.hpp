#pragma once
// Space-time fields of a 1D run in one HDF5 file (format: notes/io-formats.md), one dataset per
// named quantity — the model's σ(y,t), w(y,t), γ̇(y,t) as /sigma, /w, /gdot; a DEM run's
// profiles as /sigma, /sliding_fraction, /gdot:
//   /y      (points)         grid, fixed
//   /t      (rows)           output times, extendible
//   /<name> (rows × points)  one per quantity, extendible, chunked along time
//   root attributes          format = "rheochaos-fields", format_version = 2, quantities =
//                            "sigma,w,gdot" (the datasets in order), the run's parameters,
//                            provenance and library versions.
// Rows are appended one output time at a time and the file is flushed after each, so a run
// killed between appends leaves a file h5py can read with every complete row. The number of
// complete rows is len(/t): /t is extended last. Files of format version 1 (no `quantities`:
// always /sigma, /w, /gdot; DEM runs stored the sliding fraction under /w) are read and resumed.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rheochaos/io/attributes.hpp"

namespace rheochaos::io {

struct FieldQuantity {
  std::string name;                        // dataset name
  std::string description;                 // its `description` attribute
  std::vector<std::string> former_names;   // names older files use for it (read and resumed)
};

// sigma, w, gdot: the fields of the σ–w model.
[[nodiscard]] const std::vector<FieldQuantity>& model_field_quantities();

class Hdf5FieldWriter {
 public:
  // Creates (truncates) `path` with the grid `y` and one empty dataset per quantity (default:
  // the model's); writes `attributes` and provenance_attributes() on the root group. Throws
  // std::runtime_error naming the path if the file cannot be written, std::invalid_argument if
  // y is empty or a quantity name is bad or repeated.
  Hdf5FieldWriter(const std::filesystem::path& path, std::span<const double> y, const Attributes& attributes,
                  const std::vector<FieldQuantity>& quantities = model_field_quantities());

  // Reopens an existing field file for appending on resume: rows with t > t_keep are dropped
  // (a row at exactly t_keep is kept). Each quantity is found under its name or a former name.
  // Throws std::runtime_error if the file is not a field file, lacks a quantity or its grid
  // does not have `points` points.
  [[nodiscard]] static Hdf5FieldWriter reopen(const std::filesystem::path& path, double t_keep, std::size_t points,
                                              const std::vector<FieldQuantity>& quantities = model_field_quantities());

  Hdf5FieldWriter(Hdf5FieldWriter&&) noexcept;
  Hdf5FieldWriter& operator=(Hdf5FieldWriter&&) noexcept;
  Hdf5FieldWriter(const Hdf5FieldWriter&) = delete;
  Hdf5FieldWriter& operator=(const Hdf5FieldWriter&) = delete;
  ~Hdf5FieldWriter();

  // Appends one row per quantity (in the constructor's order) and flushes the file. Each must
  // have points() values; t must not be smaller than the previous row's (std::invalid_argument
  // otherwise).
  void append(double t, const std::vector<std::span<const double>>& rows);
  // The model's three.
  void append(double t, std::span<const double> sigma, std::span<const double> w, std::span<const double> gdot);
  // Sets (or replaces) a root attribute, e.g. the final time of a finished run.
  void set_attribute(const Attribute& attribute);

  [[nodiscard]] std::size_t rows() const;
  [[nodiscard]] std::size_t points() const;
  // The dataset names written, in order (on resume: as the file has them).
  [[nodiscard]] const std::vector<std::string>& quantities() const;
  [[nodiscard]] const std::filesystem::path& path() const;
  // Flushes and closes; throws if HDF5 reports an error. The destructor closes silently.
  void close();

 private:
  struct Impl;
  explicit Hdf5FieldWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A whole field file in memory (for tests, resume checks and small post-processing). Values are
// row-major, t.size() × y.size(): time row r, grid point i at [r * y.size() + i].
struct FieldFile {
  std::vector<double> y;
  std::vector<double> t;
  std::vector<std::string> quantities;  // the datasets, in the file's order
  std::vector<double> sigma, w, gdot;   // the model's quantities (empty if the file has none of the name)
  std::vector<std::pair<std::string, std::vector<double>>> other;  // any further ones (DEM: sliding_fraction)
  Attributes attributes;
  [[nodiscard]] std::size_t rows() const { return t.size(); }
  [[nodiscard]] std::size_t points() const { return y.size(); }
  // The values of `quantity` or, failing that, of the first of `former_names` the file has;
  // nullptr if none.
  [[nodiscard]] const std::vector<double>* quantity(const std::string& name,
                                                    const std::vector<std::string>& former_names = {}) const;
};

// Reads every complete row (len(/t)); throws std::runtime_error naming the file if it is
// unreadable or not a field file.
[[nodiscard]] FieldFile read_field_file(const std::filesystem::path& path);

}  // namespace rheochaos::io

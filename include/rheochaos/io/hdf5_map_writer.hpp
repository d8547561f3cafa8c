#pragma once
// Time series of 2D maps (e.g. the coarse-grained stress maps of a DEM run, the paper's Video 1
// frames) in one HDF5 file (format: notes/io-formats.md):
//   /x      (nx)                  cell centres along x, fixed
//   /y      (ny)                  cell centres along y, fixed
//   /t      (maps)                output times, extendible
//   /<quantity> (maps × ny × nx)  one extendible dataset per named quantity, one map per chunk
//   root attributes               the run's parameters, provenance and library versions,
//                                 format = "rheochaos-maps", quantities = "a,b,..."
// Maps are appended one output time at a time and the file is flushed after each, so a run
// killed between appends leaves every complete map readable. The number of complete maps is
// len(/t): /t is extended last.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "rheochaos/io/attributes.hpp"

namespace rheochaos::io {

class Hdf5MapWriter {
 public:
  // Creates (truncates) `path` with the cell centres `x`, `y` and one empty dataset per name in
  // `quantities` (non-empty, distinct names of letters, digits and '_', not x, y or t); writes
  // `attributes` and provenance_attributes() on the root group. Throws std::invalid_argument
  // for an empty grid or a bad quantity list, std::runtime_error naming the path if the file
  // cannot be written.
  Hdf5MapWriter(const std::filesystem::path& path, std::span<const double> x, std::span<const double> y,
                const std::vector<std::string>& quantities, const Attributes& attributes);

  // Reopens an existing map file for appending on resume: maps with t > t_keep are dropped (a
  // map at exactly t_keep is kept). Throws std::runtime_error if the file is not a map file or
  // its grid (nx, ny) or quantity list differs from the given ones.
  [[nodiscard]] static Hdf5MapWriter reopen(const std::filesystem::path& path, double t_keep, std::size_t nx,
                                            std::size_t ny, const std::vector<std::string>& quantities);

  Hdf5MapWriter(Hdf5MapWriter&&) noexcept;
  Hdf5MapWriter& operator=(Hdf5MapWriter&&) noexcept;
  Hdf5MapWriter(const Hdf5MapWriter&) = delete;
  Hdf5MapWriter& operator=(const Hdf5MapWriter&) = delete;
  ~Hdf5MapWriter();

  // Appends one map per quantity (in the constructor's order, each row-major ny × nx: value of
  // cell (ix, iy) at [iy * nx + ix]) at time t and flushes the file. Throws
  // std::invalid_argument if the number of maps or a map's size is wrong, or t is smaller
  // than the previous map's.
  void append(double t, const std::vector<std::span<const double>>& maps);
  // Sets (or replaces) a root attribute.
  void set_attribute(const Attribute& attribute);

  [[nodiscard]] std::size_t maps() const;
  [[nodiscard]] std::size_t nx() const;
  [[nodiscard]] std::size_t ny() const;
  [[nodiscard]] const std::vector<std::string>& quantities() const;
  [[nodiscard]] const std::filesystem::path& path() const;
  // Flushes and closes; throws if HDF5 reports an error. The destructor closes silently.
  void close();

 private:
  struct Impl;
  explicit Hdf5MapWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A whole map file in memory (tests, resume checks, small post-processing).
struct MapFile {
  std::vector<double> x, y, t;
  // Per quantity, maps() × ny × nx values: map m, cell (ix, iy) at [(m * ny + iy) * nx + ix].
  std::vector<std::pair<std::string, std::vector<double>>> quantities;
  Attributes attributes;
  [[nodiscard]] std::size_t maps() const { return t.size(); }
  [[nodiscard]] std::size_t nx() const { return x.size(); }
  [[nodiscard]] std::size_t ny() const { return y.size(); }
  // The values of quantity `name`, or nullptr.
  [[nodiscard]] const std::vector<double>* quantity(const std::string& name) const;
};

// Reads every complete map (len(/t)) of every quantity; throws std::runtime_error naming the
// file if it is unreadable or not a map file.
[[nodiscard]] MapFile read_map_file(const std::filesystem::path& path);

}  // namespace rheochaos::io

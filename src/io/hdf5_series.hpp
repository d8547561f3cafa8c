#pragma once
// Private to src/io: the time-dependent part that the field and the map files share — an
// extendible /t and one extendible dataset per named quantity, each (rows × shape), appended
// one output time at a time (quantities first, /t last, then a flush, so len(/t) counts complete
// rows), truncated to t <= t_keep on resume, and read back whole.
#include <span>
#include <string>
#include <vector>

#include "hdf5_handles.hpp"

namespace rheochaos::io::h5 {

// "a,b,c" and back (the `quantities` root attribute).
[[nodiscard]] std::string join_names(const std::vector<std::string>& names);
[[nodiscard]] std::vector<std::string> split_names(const std::string& text);

class Series {
 public:
  struct Quantity {
    std::string name;         // dataset name: letters, digits, '_' (not t or an axis)
    std::string description;  // its `description` attribute (empty: none)
  };

  // Throws std::invalid_argument for an empty list or a bad or repeated name (`reserved`: the
  // names of the file's axes); create() checks too — call it first to create no file.
  static void validate(const std::vector<std::string>& names, const std::vector<std::string>& reserved,
                       const std::string& context);
  // Creates /t and the quantities' datasets of shape (0, shape...), chunked by `chunk_rows`
  // rows, each with a `dimensions` attribute (validate() first).
  static Series create(hid_t file, const std::vector<Quantity>& quantities, const std::vector<hsize_t>& shape,
                       hsize_t chunk_rows, const std::string& dimensions, const std::vector<std::string>& reserved,
                       const std::string& context);
  // Opens the datasets `names` (each of shape (rows, shape...)) and /t, and drops every row with
  // t > t_keep. Throws std::runtime_error naming a missing or malformed dataset.
  static Series reopen(hid_t file, const std::vector<std::string>& names, const std::vector<hsize_t>& shape,
                       double t_keep, const std::string& context);

  // One row per quantity, in the order given at creation; throws std::invalid_argument for a
  // wrong number or size of rows or a t smaller than the last row's.
  void append(hid_t file, double t, const std::vector<std::span<const double>>& rows);
  void close();

  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }

 private:
  [[nodiscard]] std::size_t row_size() const;
  void set_rows(hid_t set, std::size_t rows, bool is_time) const;
  void write_row(hid_t set, std::size_t row, const double* data, bool is_time) const;

  std::string context_;
  std::vector<std::string> names_;
  std::vector<hsize_t> shape_;
  Handle t_;
  std::vector<Handle> sets_;
  std::size_t rows_ = 0;
  double last_t_ = 0.0;
};

// The first `rows` rows of a (rows × shape) dataset, row-major; std::runtime_error naming
// `where` if its shape does not fit.
[[nodiscard]] std::vector<double> read_rows(hid_t file, const std::string& name, std::size_t rows,
                                            const std::vector<hsize_t>& shape, const std::string& context);

}  // namespace rheochaos::io::h5

#pragma once
// NumPy arrays in and out: results hand their std::vector to NumPy (no copy); inputs are viewed
// where they are contiguous doubles (py::array::forcecast converts the others once).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace rheochaos::python {

using InputArray = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;

// A one-dimensional array's values; std::invalid_argument (ValueError) for another shape.
inline std::span<const double> as_span(const InputArray& a, const std::string& name) {
  if (a.ndim() != 1) {
    throw std::invalid_argument(name + " must be one-dimensional, not of shape with " + std::to_string(a.ndim()) +
                                " dimensions");
  }
  return {a.data(), static_cast<std::size_t>(a.shape(0))};
}

// The vector's storage as a NumPy array of shape {values.size()} or {rows, values.size()/rows}.
inline pybind11::array_t<double> to_numpy(std::vector<double> values, std::size_t rows = 0) {
  auto* owner = new std::vector<double>(std::move(values));
  pybind11::capsule free_when_done(owner, [](void* p) { delete static_cast<std::vector<double>*>(p); });
  if (rows == 0) return {{owner->size()}, {sizeof(double)}, owner->data(), free_when_done};
  const std::size_t columns = owner->size() / rows;
  return {{rows, columns}, {columns * sizeof(double), sizeof(double)}, owner->data(), free_when_done};
}

// A copy of a view (for data valid during a callback only).
inline pybind11::array_t<double> copy_to_numpy(std::span<const double> values) {
  return to_numpy(std::vector<double>(values.begin(), values.end()));
}

}  // namespace rheochaos::python

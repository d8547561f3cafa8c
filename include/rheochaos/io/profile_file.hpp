#pragma once
// An initial profile σ(y), w(y) read from a file and placed on a grid's nodes: an HDF5 field
// file (its last row) or a numeric table with columns (sigma, w), (y, sigma, w) or named columns
// y/sigma/w. With y, linear interpolation onto the nodes (the table must cover the grid);
// without, one row per node.
#include <filesystem>
#include <span>
#include <vector>

namespace rheochaos::io {

struct Profile {
  std::vector<double> sigma, w;  // at the nodes
};

// Throws std::invalid_argument with a one-line message naming the file: unreadable, no rows,
// non-finite values, y not increasing or not covering the nodes, a row count that is not the
// number of nodes (without y).
[[nodiscard]] Profile read_profile(const std::filesystem::path& file, std::span<const double> nodes);

}  // namespace rheochaos::io

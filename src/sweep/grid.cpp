#include "rheochaos/sweep/grid.hpp"

#include <stdexcept>

namespace rheochaos::sweep {

void Grid::validate() const {
  x.validate();
  if (y) {
    y->validate();
    if (y->parameter == x.parameter) {
      throw std::invalid_argument("sweep axis " + std::string(to_string(x.parameter)) + " given twice (x and y)");
    }
  }
  if (seeds < 1) throw std::invalid_argument("sweep seeds = " + std::to_string(seeds) + " (>= 1)");
}

std::size_t Grid::points() const {
  return static_cast<std::size_t>(x.points) * static_cast<std::size_t>(y ? y->points : 1);
}

Task Grid::task(std::size_t index) const {
  if (index >= tasks()) {
    throw std::out_of_range("sweep task " + std::to_string(index) + " of " + std::to_string(tasks()));
  }
  Task t;
  t.index = index;
  t.point = index / static_cast<std::size_t>(seeds);
  t.seed = static_cast<int>(index % static_cast<std::size_t>(seeds));
  const auto nx = static_cast<std::size_t>(x.points);
  t.ix = static_cast<int>(t.point % nx);
  t.iy = static_cast<int>(t.point / nx);
  t.x = x.values()[static_cast<std::size_t>(t.ix)];
  if (y) t.y = y->values()[static_cast<std::size_t>(t.iy)];
  return t;
}

std::string Grid::text() const {
  return "x=" + x.text() + (y ? " y=" + y->text() : std::string()) + " seeds=" + std::to_string(seeds);
}

}  // namespace rheochaos::sweep

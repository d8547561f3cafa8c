#include "rheochaos/pde/grid_settings.hpp"

#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::pde {

void GridSettings::validate() const {
  base::require_positive("L", length);
  if (points < 2) throw std::invalid_argument("points = " + std::to_string(points) + " is too few for a grid");
  // A typo such as 10⁸ points would allocate until the machine swaps (the spectral schemes have
  // their own, lower limit in the discretisation).
  constexpr int max_points = 1'000'000;
  if (points > max_points) {
    throw std::invalid_argument("points = " + std::to_string(points) + " is too fine: at most " +
                                std::to_string(max_points));
  }
}

std::shared_ptr<const Discretisation> GridSettings::make_grid(model::BoundaryCondition bc, double plate_mass) const {
  validate();
  return make_discretisation(scheme, bc, length, intervals_for_points(bc, points), plate_mass);
}

}  // namespace rheochaos::pde

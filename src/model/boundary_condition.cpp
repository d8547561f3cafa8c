#include "rheochaos/model/boundary_condition.hpp"

#include <stdexcept>

namespace rheochaos::model {

std::string_view to_string(BoundaryCondition bc) {
  switch (bc) {
    case BoundaryCondition::stress_both_walls: return "walls";
    case BoundaryCondition::stress_top: return "top";
    case BoundaryCondition::massive_plate: return "plate";
    case BoundaryCondition::periodic_rate: return "rate";
  }
  return "?";
}

BoundaryCondition parse_boundary_condition(std::string_view name) {
  for (auto bc : {BoundaryCondition::stress_both_walls, BoundaryCondition::stress_top,
                  BoundaryCondition::massive_plate, BoundaryCondition::periodic_rate}) {
    if (name == to_string(bc)) return bc;
  }
  throw std::invalid_argument("boundary condition '" + std::string(name) +
                              "' is not one of walls, top, plate, rate");
}

}  // namespace rheochaos::model

#pragma once
// The boundary conditions of the 1D model on y ∈ [0, L]. They fix which wavenumbers a
// perturbation may have, so the stability analysis and the integrators share this one list.
#include <string>
#include <string_view>

namespace rheochaos::model {

enum class BoundaryCondition {
  stress_both_walls,  // σ = σ₀ at y = 0 and y = L (default); modes sin(nπy/L), n ≥ 1
  stress_top,         // bottom wall at rest (∂ᵧσ = 0), σ = σ₀ at the top; cos((n+½)πy/L)
  massive_plate,      // bottom at rest, top plate of mass M per unit area driven by σ₀:
                      // M ∂ᵧσ = σ₀ − σ at y = L, since ∂ₜv = ∂ᵧσ there (density 1, so M
                      // is a length)
  periodic_rate,      // mean strain rate imposed, periodic in y; modes e^{2πiny/L}
};

// "walls", "top", "plate", "rate" — the CLI's --bc names.
[[nodiscard]] std::string_view to_string(BoundaryCondition);
// Throws std::invalid_argument naming the text if it is none of the above.
[[nodiscard]] BoundaryCondition parse_boundary_condition(std::string_view name);

}  // namespace rheochaos::model

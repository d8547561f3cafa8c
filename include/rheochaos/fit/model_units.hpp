#pragma once
// From the data's units to the model's (b = c = 1, density 1), for coefficients fitted in the
// data's units. With σ = S σ', γ̇ = R γ̇', t = T t', y = ℓ y':
//   γ̇ = aσ^½ − bσ + cσ²  has b' = bS/R = 1 and c' = cS²/R = 1 for S = b/c, R = b²/c, and then
//   a' = a √S / R = a √c / b^{3/2};
//   ∂ₜw = −(γ̇/Γ)(w − bσ) keeps Γ (a strain) for T = 1/R;
//   ρ ∂ₜγ̇ = ∂ᵧ²σ (ρ the mass density; the model has ρ = 1) needs ρ R ℓ² = S T: ℓ = √(S/ρ)/R;
//   a plate of mass M per unit area (M dV/dt = σ₀ − σ) has M' = M/(ρ ℓ).
// For the DEM's disks of unit mass, ρ = N/(L_x L_y) = φ/(π⟨r²⟩).
#include <limits>
#include <optional>

namespace rheochaos::fit {

struct ModelUnits {
  double stress = 0.0;  // S: one model stress unit in data units
  double rate = 0.0;    // R
  double time = 0.0;    // T = 1/R
  // Only with a density: ℓ and the plate-mass unit ρℓ (NaN otherwise).
  double length = std::numeric_limits<double>::quiet_NaN();
  double plate_mass = std::numeric_limits<double>::quiet_NaN();
  std::optional<double> density;

  // a in model units, a √c / b^{3/2} = a √S / R.
  [[nodiscard]] double model_a(double a) const;
};

// Throws std::invalid_argument naming the value if b or c is not > 0 (then the model's units do
// not exist) or the density is not > 0.
[[nodiscard]] ModelUnits model_units(double b, double c, std::optional<double> density = std::nullopt);

}  // namespace rheochaos::fit

#pragma once
// Closed forms for the flow curve γ̇ = a σ^½ − bσ + cσ². With s = σ^½:
//   dγ̇/dσ < 0  ⇔  4c s³ − 2b s + a < 0; the cubic first touches 0 (double root) at
//     s_c² = b/(6c), a_c = (4/3) b s_c          — the critical point (φ_c, σ_c = b/(6c)).
//   γ̇ < 0      ⇔  c s³ − b s + a < 0; double root at
//     s_σ² = b/(3c), a_σ = (2/3) b s_σ          — the yield point (φ_σ, σ = b/(3c)).
//   Hence a_σ/a_c = 1/√2 for every b, c.
#include <cmath>

namespace rheochaos::model {

[[nodiscard]] inline double critical_a(double b, double c) {
  return 4.0 / 3.0 * b * std::sqrt(b / (6.0 * c));
}
[[nodiscard]] inline double critical_stress(double b, double c) { return b / (6.0 * c); }
[[nodiscard]] inline double yield_a(double b, double c) {
  return 2.0 / 3.0 * b * std::sqrt(b / (3.0 * c));
}
[[nodiscard]] inline double yield_point_stress(double b, double c) { return b / (3.0 * c); }
[[nodiscard]] inline double yield_to_critical_ratio() { return 1.0 / std::sqrt(2.0); }

}  // namespace rheochaos::model

#pragma once
// The constitutive law of frictional grains at one packing fraction (paper, Eq. 1):
//   γ̇(σ)  = a σ^½ − b σ + c σ²      (with friction)
//   γ̇₀(σ) = a σ^½ + c σ²            (frictionless part; the frictional contacts remove w* = bσ)
// Everything is also available in the odd variable s = sign(σ)|σ|^½ (σ = s|s|), in which the
// law is a polynomial and the σ^½ singularity at σ = 0 disappears: dγ̇₀/ds = a + 4c|s|³ is
// bounded, while dγ̇₀/dσ = a/(2√σ) + 2cσ diverges at σ = 0 for a > 0.
#include <cmath>

namespace rheochaos::model {

// How the law is continued to σ < 0, which strong excursions of the PDE can reach.
enum class NegativeStress {
  odd_extension,  // γ̇₀(−σ) = −γ̇₀(σ): σ^½ → sign(σ)|σ|^½, σ² → σ|σ| (default)
  reject,         // the paper's literal form: σ < 0 is outside the model, evaluation throws
};

struct FlowCurve {
  double a = 0.0;  // Bagnold-like coefficient a(φ), ≥ 0 for physical laws
  double b = 1.0;  // frictional reduction, w* = bσ
  double c = 1.0;  // plastic-flow coefficient
  NegativeStress negative_stress = NegativeStress::odd_extension;

  // Strain rate of the frictional system, γ̇(σ).
  [[nodiscard]] double strain_rate(double sigma) const;
  // Frictionless part γ̇₀(σ).
  [[nodiscard]] double frictionless_strain_rate(double sigma) const;
  // dγ̇/dσ; diverges as σ → 0⁺ when a > 0.
  [[nodiscard]] double strain_rate_slope(double sigma) const;
  // dγ̇₀/dσ = a/(2√σ) + 2cσ: the "mass factor" of the σ equation.
  [[nodiscard]] double frictionless_slope(double sigma) const;
  // d²γ̇/dσ² = d²γ̇₀/dσ² = −a/(4σ^{3/2}) + 2c (odd in σ for the odd extension).
  [[nodiscard]] double strain_rate_curvature(double sigma) const;
  // The stationary microstructure w* = bσ.
  [[nodiscard]] double stationary_microstructure(double sigma) const { return b * sigma; }

  // In s = sign(σ)|σ|^½: γ̇₀ = a s + c s|s|³ and dγ̇₀/ds = a + 4c|s|³ (bounded).
  // (Inline: the semi-discrete system evaluates them at every node of every right-hand side.)
  [[nodiscard]] double frictionless_strain_rate_s(double s) const {
    const double abs_s = std::fabs(s);
    return a * s + c * s * abs_s * abs_s * abs_s;
  }
  [[nodiscard]] double frictionless_slope_s(double s) const {
    const double abs_s = std::fabs(s);
    return a + 4.0 * c * abs_s * abs_s * abs_s;
  }

  // Throws std::invalid_argument naming the offending coefficient if b < 0, c ≤ 0 or any is
  // not finite.
  void validate() const;
};

// s = sign(σ)|σ|^½ and its inverse σ = s|s|.
[[nodiscard]] double odd_sqrt(double sigma);
[[nodiscard]] inline double odd_square(double s) { return s < 0 ? -s * s : s * s; }

}  // namespace rheochaos::model

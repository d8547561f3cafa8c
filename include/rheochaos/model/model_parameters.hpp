#pragma once
// The σ–w model's parameters, consumed by the stability analysis, the integrators and (later)
// the tangent dynamics and the fitting objective. A plain value type: cheap to copy (the a(φ)
// law is shared and immutable), no global state.
#include <memory>
#include <string>

#include "rheochaos/model/flow_curve.hpp"
#include "rheochaos/model/packing_law.hpp"

namespace rheochaos::model {

// How the relaxation rate γ̇/Γ of ∂ₜw = −(γ̇/Γ)(w − bσ) treats γ̇ < 0 (local_dynamics.hpp).
enum class RelaxationRate {
  literal,   // γ̇/Γ as in the paper: anti-relaxes where γ̇ < 0 (runs away in strong excursions);
             // the form the linear stability of the jammed state linearises
  absolute,  // |γ̇|/Γ: rearrangements happen whatever the sign of the shear (the default before 0.2)
  positive,  // max(γ̇, 0)/Γ: no rearrangement without forward shear, so jammed states attract
  braked,    // literal where it relaxes, absolute where literal would anti-relax: where γ̇ < 0, w
             // always decreases (ẇ = −(|γ̇|/Γ)|w − bσ|), so friction can stop flow but never
             // drives it backward; backward strain left by a transient is braked back to rest
};
inline constexpr RelaxationRate all_relaxation_rates[] = {RelaxationRate::literal, RelaxationRate::absolute,
                                                          RelaxationRate::positive, RelaxationRate::braked};

// braked's default corner width. The sharp brake (0) makes the tangent equations' Jacobian
// jump at every kink crossing: at default tolerances its λ₁ came out ~7 % high (0.593 against
// 0.554 at 10× tighter tolerances) and cost 2–4× more; ε = 10⁻⁴ gave 0.529/0.530 at both
// tolerances (README, "Relaxation rates"). It changes γ̇ only where γ̇ < ε and w − bσ > −ε.
inline constexpr double default_brake_width = 1e-4;

struct ModelParameters {
  std::shared_ptr<const PackingLaw> packing_law =
      std::make_shared<PowerLawPacking>(PowerLawPacking::paper_default());
  double b = 1.0;
  double c = 1.0;
  double Gamma = 1e-3;  // τ = Γ/γ̇: relaxation strain of the microstructure
  NegativeStress negative_stress = NegativeStress::odd_extension;
  RelaxationRate relaxation_rate = RelaxationRate::braked;
  // braked only (the other rates ignore it): width in γ̇ and w − bσ of its rounded corners
  // (local_dynamics.hpp); 0 is the sharp brake.
  double brake_width = default_brake_width;

  // The flow curve at packing fraction φ (throws if φ is outside the law's range).
  [[nodiscard]] FlowCurve flow_curve(double phi) const;
  // Throws std::invalid_argument naming the first bad parameter.
  void validate() const;
  [[nodiscard]] std::string description() const;
  // brake_width where the rate uses it (braked), else 0.
  [[nodiscard]] double effective_brake_width() const {
    return relaxation_rate == RelaxationRate::braked ? brake_width : 0.0;
  }
};

// Throws std::invalid_argument unless width is finite and ≥ 0, and 0 unless rate is braked.
void validate_brake_width(RelaxationRate rate, double width);

[[nodiscard]] const char* to_string(NegativeStress);
[[nodiscard]] const char* to_string(RelaxationRate);

}  // namespace rheochaos::model

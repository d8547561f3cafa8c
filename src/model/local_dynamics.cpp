#include "rheochaos/model/local_dynamics.hpp"

#include <sstream>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::model {

LocalDynamics::LocalDynamics(FlowCurve fc, double Gamma, RelaxationRate relaxation, double brake_width)
    : fc_(fc), Gamma_(Gamma), relaxation_(relaxation), brake_width_(brake_width) {
  fc_.validate();
  base::require_positive("Gamma", Gamma_);
  validate_brake_width(relaxation_, brake_width_);
}

LocalDynamics LocalDynamics::at(const ModelParameters& p, double phi) {
  return {p.flow_curve(phi), p.Gamma, p.relaxation_rate, p.effective_brake_width()};
}

LocalSensitivities LocalDynamics::parameter_derivatives(double s, double w) const {
  // σ = s|s| is a state variable: it does not depend on the parameters. γ̇ = a s + c s|s|³ − w,
  // m = a + 4c|s|³, dm/ds = 12c s|s|, R = ρ(γ̇)/Γ, ẇ = −R (w − bσ).
  const double abs_s = std::fabs(s);
  const double s_abs3 = s * abs_s * abs_s * abs_s;
  const double sigma = odd_square(s);
  const double gdot = strain_rate(s, w);
  const double excess = w - fc_.b * sigma;
  const double R = relaxation(gdot, excess), dR = relaxation_slope(gdot, excess);
  LocalSensitivities d;
  d.gdot = {s, 0.0, s_abs3, 0.0};
  d.mass = {1.0, 0.0, 4.0 * abs_s * abs_s * abs_s, 0.0};
  d.mass_slope = {0.0, 0.0, 12.0 * s * abs_s, 0.0};
  d.rate = {dR * d.gdot.a, 0.0, dR * d.gdot.c, -R / Gamma_};
  if (in_rounded_corner(gdot, excess)) {
    // ẇ = −F(γ̇, e): a and c act through γ̇, b through e = w − bσ, and F ∝ 1/Γ.
    const Flux f = relaxation_flux(gdot, excess);
    d.wdot = {-f.d_gdot * d.gdot.a, f.d_excess * sigma, -f.d_gdot * d.gdot.c, f.value / Gamma_};
  } else {
    d.wdot = {-d.rate.a * excess, R * sigma, -d.rate.c * excess, -d.rate.Gamma * excess};
  }
  return d;
}

std::string LocalDynamics::description() const {
  std::ostringstream out;
  out.precision(17);
  out << "a=" << fc_.a << ", b=" << fc_.b << ", c=" << fc_.c << ", Gamma=" << Gamma_
      << ", relaxation rate: " << to_string(relaxation_);
  if (brake_width_ > 0) out << ", brake width: " << brake_width_;
  return out.str();
}

}  // namespace rheochaos::model

// braked with a brake width ε: the rounded corners of its flux F(γ̇, e), e = w − bσ. What the
// rounding must keep (local_dynamics.hpp): F exactly braked's outside the corner (γ̇ ≥ ε or
// e ≤ −ε), F ≥ 0 (ẇ ≤ 0) wherever γ̇ < 0, a distance to braked's F bounded by (3ε/8)(|γ̇|+|e|+ε)/Γ,
// continuous first derivatives (the tangent equations' Jacobian) and exact derivatives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "rheochaos/model/local_dynamics.hpp"
#include "rheochaos/model/model_spec.hpp"

using namespace rheochaos::model;

namespace {

constexpr double a = 0.467, b = 0.8, c = 1.3, Gamma = 2e-3;

LocalDynamics braked(double width, double pa = a, double pb = b, double pc = c, double pG = Gamma) {
  return {FlowCurve{pa, pb, pc}, pG, RelaxationRate::braked, width};
}

double central_difference(const std::function<double(double)>& f, double x, double h = 1e-7) {
  return (f(x + h) - f(x - h)) / (2 * h);
}

// A grid over the corner and beyond it, in units of the width.
template <class F>
void for_each_point(double width, F&& f) {
  for (int i = -40; i <= 40; ++i) {
    for (int j = -40; j <= 40; ++j) f(0.05 * i * width + 1e-3 * width, 0.05 * j * width - 2e-3 * width);
  }
}

}  // namespace

TEST(RoundedBrake, EqualsTheSharpBrakeOutsideItsCorner) {
  const double width = 0.01;
  const LocalDynamics sharp = braked(0.0), rounded = braked(width);
  int outside = 0;
  for_each_point(width, [&](double gdot, double excess) {
    if (gdot < width && excess > -width) return;
    ++outside;
    const auto f = rounded.relaxation_flux(gdot, excess), g = sharp.relaxation_flux(gdot, excess);
    EXPECT_EQ(f.value, g.value) << gdot << " " << excess;
    EXPECT_EQ(f.d_gdot, g.d_gdot) << gdot << " " << excess;
    EXPECT_EQ(f.d_excess, g.d_excess) << gdot << " " << excess;
  });
  EXPECT_GT(outside, 1000);
}

TEST(RoundedBrake, BrakesBackwardFlowAndStaysCloseToTheSharpBrake) {
  for (double width : {1e-4, 0.01, 0.3}) {
    const LocalDynamics sharp = braked(0.0), rounded = braked(width);
    double largest_change = 0.0;
    for_each_point(width, [&](double gdot, double excess) {
      const double f = rounded.relaxation_flux(gdot, excess).value;
      if (gdot < 0) {
        EXPECT_GE(f, 0.0) << "width " << width << " at " << gdot << ", " << excess;
      }
      const double change = std::fabs(f - sharp.relaxation_flux(gdot, excess).value) * Gamma;
      EXPECT_LE(change, 0.375 * width * (std::fabs(gdot) + std::fabs(excess) + width) * (1 + 1e-12));
      largest_change = std::max(largest_change, change);
    });
    EXPECT_GT(largest_change, 0.01 * width * width);  // the rounding does something
  }
}

TEST(RoundedBrake, FirstDerivativesAreContinuousAcrossTheCornerEdges) {
  const double width = 0.01, jump = 1e-10;
  const LocalDynamics rounded = braked(width);
  for (double other : {-0.5 * width, 0.3 * width, 2 * width}) {
    // Across γ̇ = ±ε at fixed e, and across e = ±ε at fixed γ̇.
    for (double edge : {-width, width}) {
      const auto below = rounded.relaxation_flux(edge - jump, other), above = rounded.relaxation_flux(edge + jump, other);
      EXPECT_NEAR(below.d_gdot, above.d_gdot, 1e-6 / Gamma) << "gdot edge " << edge << " e " << other;
      EXPECT_NEAR(below.d_excess, above.d_excess, 1e-6 / Gamma) << "gdot edge " << edge << " e " << other;
      const auto left = rounded.relaxation_flux(other, edge - jump), right = rounded.relaxation_flux(other, edge + jump);
      EXPECT_NEAR(left.d_gdot, right.d_gdot, 1e-6 / Gamma) << "e edge " << edge << " gdot " << other;
      EXPECT_NEAR(left.d_excess, right.d_excess, 1e-6 / Gamma) << "e edge " << edge << " gdot " << other;
    }
  }
  // The sharp brake jumps there: ∂F/∂γ̇ by 2e/Γ at γ̇ = 0 (e > 0).
  const LocalDynamics sharp = braked(0.0);
  EXPECT_NEAR(sharp.relaxation_flux(jump, 0.1).d_gdot - sharp.relaxation_flux(-jump, 0.1).d_gdot, 0.2 / Gamma, 1e-6 / Gamma);
}

TEST(RoundedBrake, DerivativesAreDifferenceQuotientsInsideTheCorner) {
  const double width = 0.3;  // wide enough that these nodes lie in the corner
  const LocalDynamics d = braked(width);
  int inside = 0;
  for (const double s : {0.2, 0.45, -0.3}) {
    for (const double w : {0.05, 0.1, 0.2, 0.35}) {
      const LocalLinearisation l = d.linearise(s, w);
      const double excess = w - b * l.sigma;
      if (l.gdot < width && excess > -width) ++inside;
      const std::string at = "s=" + std::to_string(s) + " w=" + std::to_string(w);
      const double ws = central_difference([&](double x) { return d.microstructure_rate(x, w); }, s);
      const double ww = central_difference([&](double x) { return d.microstructure_rate(s, x); }, w);
      EXPECT_NEAR(l.wdot_s, ws, 1e-6 * (1 + std::fabs(ws))) << at;
      EXPECT_NEAR(l.wdot_w, ww, 1e-6 * (1 + std::fabs(ww))) << at;
      const LocalSensitivities sens = d.parameter_derivatives(s, w);
      const auto wdot = [&](double pa, double pb, double pc, double pG) { return braked(width, pa, pb, pc, pG).microstructure_rate(s, w); };
      EXPECT_NEAR(sens.wdot.a, central_difference([&](double x) { return wdot(x, b, c, Gamma); }, a), 1e-6 * (1 + std::fabs(sens.wdot.a))) << at;
      EXPECT_NEAR(sens.wdot.b, central_difference([&](double x) { return wdot(a, x, c, Gamma); }, b), 1e-6 * (1 + std::fabs(sens.wdot.b))) << at;
      EXPECT_NEAR(sens.wdot.c, central_difference([&](double x) { return wdot(a, b, x, Gamma); }, c), 1e-6 * (1 + std::fabs(sens.wdot.c))) << at;
      const double dG = (wdot(a, b, c, Gamma * (1 + 1e-6)) - wdot(a, b, c, Gamma * (1 - 1e-6))) / (2e-6 * Gamma);
      EXPECT_NEAR(sens.wdot.Gamma, dG, 1e-6 * (1 + std::fabs(dG))) << at;
    }
  }
  EXPECT_GE(inside, 4);
}

TEST(RoundedBrake, KeepsTheStationaryStatesAndTheirLinearisation) {
  const double width = 1e-3;
  // Jammed: γ̇ = 0 with w = γ̇₀(σ) ≤ bσ − ε (a small a, so that γ̇(σ) < 0); flowing: w = bσ, γ̇ ≥ ε.
  const LocalDynamics sharp = braked(0.0, 0.1), rounded = braked(width, 0.1);
  int checked = 0;
  for (double sigma : {0.2, 0.3, 0.5, 1.0, 2.0}) {
    const double s = odd_sqrt(sigma);
    for (double w : {rounded.jammed_microstructure(sigma), rounded.flowing_microstructure(sigma)}) {
      const double gdot = rounded.strain_rate(s, w), excess = w - b * sigma;
      if (!(excess <= -width || (std::fabs(excess) < 1e-12 && gdot >= width))) continue;
      ++checked;
      const LocalLinearisation r = rounded.linearise(s, w), q = sharp.linearise(s, w);
      EXPECT_NEAR(r.wdot, 0.0, 1e-12);
      EXPECT_EQ(r.wdot_s, q.wdot_s) << sigma;
      EXPECT_EQ(r.wdot_w, q.wdot_w) << sigma;
    }
  }
  EXPECT_EQ(checked, 5);  // jammed at σ = 0.2, 0.3, 0.5 (γ̇(σ) < 0), flowing at 1 and 2
}

TEST(RoundedBrake, RejectsBadWidths) {
  EXPECT_THROW(braked(-1e-3), std::invalid_argument);
  EXPECT_THROW(braked(NAN), std::invalid_argument);
  EXPECT_THROW(LocalDynamics(FlowCurve{a, b, c}, Gamma, RelaxationRate::literal, 1e-3), std::invalid_argument);
  ModelSpec spec;
  spec.brake_width = 1e-4;
  EXPECT_DOUBLE_EQ(LocalDynamics::at(spec.build(), 0.7975).brake_width(), 1e-4);
  spec.relaxation = "positive";
  try {
    (void)spec.build();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("brake width 1e-04"), std::string::npos) << e.what();
  }
}

TEST(RoundedBrake, IsTheDefaultForBrakedAndIgnoredByTheOtherRates) {
  ModelSpec spec;  // width unset
  const ModelParameters braked_default = spec.build();
  EXPECT_EQ(braked_default.relaxation_rate, RelaxationRate::braked);
  EXPECT_DOUBLE_EQ(LocalDynamics::at(braked_default, 0.7975).brake_width(), default_brake_width);
  EXPECT_NE(braked_default.description().find("brake width"), std::string::npos);
  spec.brake_width = 0.0;  // the sharp brake, stated
  EXPECT_DOUBLE_EQ(LocalDynamics::at(spec.build(), 0.7975).brake_width(), 0.0);
  spec.brake_width.reset();
  spec.relaxation = "positive";  // the default width is not "given", so no error
  const ModelParameters positive = spec.build();
  EXPECT_DOUBLE_EQ(LocalDynamics::at(positive, 0.7975).brake_width(), 0.0);
  EXPECT_EQ(positive.description().find("brake width"), std::string::npos);
  // Parameters set in C++ keep the default width when the rate changes; only braked uses it.
  ModelParameters p;
  p.relaxation_rate = RelaxationRate::absolute;
  EXPECT_NO_THROW(p.validate());
  EXPECT_DOUBLE_EQ(p.effective_brake_width(), 0.0);
  EXPECT_DOUBLE_EQ(LocalDynamics::at(p, 0.7975).brake_width(), 0.0);
}

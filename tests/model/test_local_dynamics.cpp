// The local σ–w equations at one node: values against the model's formulas, every state and
// parameter derivative against central difference quotients, for every relaxation rate.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <functional>
#include <stdexcept>
#include <string>

#include "rheochaos/model/local_dynamics.hpp"
#include "rheochaos/model/model_spec.hpp"

using namespace rheochaos::model;

namespace {

constexpr RelaxationRate all_rates[] = {RelaxationRate::literal, RelaxationRate::absolute,
                                        RelaxationRate::positive, RelaxationRate::braked};

double central_difference(const std::function<double(double)>& f, double x, double h = 1e-6) {
  return (f(x + h) - f(x - h)) / (2 * h);
}

void expect_derivative(double analytic, const std::function<double(double)>& f, double x,
                       const std::string& what, double h = 1e-6) {
  const double numeric = central_difference(f, x, h);
  EXPECT_NEAR(analytic, numeric, 1e-6 * (1 + std::fabs(numeric))) << what << " at " << x;
}

// Nodes (s, w) with σ of both signs and γ̇ of both signs, all |γ̇| ≫ the difference step.
struct Node {
  double s, w;
};
constexpr Node nodes[] = {{0.41, 0.05}, {0.41, 0.6}, {-0.3, 0.02}, {-0.3, -0.4}, {1.2, 1.0}, {0.0, 0.2}};

LocalDynamics dynamics(RelaxationRate r, double a = 0.467, double b = 0.8, double c = 1.3, double Gamma = 2e-3) {
  return {FlowCurve{a, b, c}, Gamma, r};
}

}  // namespace

TEST(LocalDynamics, EvaluatesTheModelEquations) {
  for (auto r : all_rates) {
    const LocalDynamics d = dynamics(r);
    for (auto [s, w] : nodes) {
      const double sigma = s * std::fabs(s);
      const double gdot = 0.467 * s + 1.3 * s * std::pow(std::fabs(s), 3) - w;
      EXPECT_NEAR(d.strain_rate(s, w), gdot, 1e-14);
      EXPECT_NEAR(d.mass(s), 0.467 + 4 * 1.3 * std::pow(std::fabs(s), 3), 1e-14);
      const double excess = w - 0.8 * sigma;
      const double rho = r == RelaxationRate::literal    ? gdot
                         : r == RelaxationRate::absolute ? std::fabs(gdot)
                         : r == RelaxationRate::positive ? std::max(gdot, 0.0)
                         : (gdot < 0 && excess > 0)      ? std::fabs(gdot)
                                                         : gdot;
      EXPECT_NEAR(d.relaxation(gdot, excess), rho / 2e-3, 1e-10);
      EXPECT_NEAR(d.microstructure_rate(s, w), -rho / 2e-3 * (w - 0.8 * sigma), 1e-10);
      const LocalLinearisation l = d.linearise(s, w);
      EXPECT_DOUBLE_EQ(l.sigma, sigma);
      EXPECT_DOUBLE_EQ(l.gdot, d.strain_rate(s, w));
      EXPECT_DOUBLE_EQ(l.wdot, d.microstructure_rate(s, w));
      EXPECT_DOUBLE_EQ(l.rate, d.relaxation(l.gdot, w - 0.8 * sigma));
    }
  }
}

TEST(LocalDynamics, StateDerivativesAreDifferenceQuotients) {
  for (auto r : all_rates) {
    const LocalDynamics d = dynamics(r);
    for (auto [s, w] : nodes) {
      const LocalLinearisation l = d.linearise(s, w);
      const std::string at = std::string(to_string(r)) + " s=" + std::to_string(s) + " w=" + std::to_string(w);
      expect_derivative(l.mass, [&](double x) { return d.strain_rate(x, w); }, s, "dgdot/ds " + at);
      expect_derivative(-1.0, [&](double x) { return d.strain_rate(s, x); }, w, "dgdot/dw " + at);
      expect_derivative(l.mass_slope, [&](double x) { return d.mass(x); }, s, "dm/ds " + at);
      const double excess = w - 0.8 * s * std::fabs(s);
      expect_derivative(l.rate_slope, [&](double x) { return d.relaxation(x, excess); }, l.gdot, "dR/dgdot " + at);
      // σ = s|s| has a jump in its second derivative at s = 0, which makes the central
      // difference first-order accurate there: a smaller step.
      expect_derivative(l.wdot_s, [&](double x) { return d.microstructure_rate(x, w); }, s, "dwdot/ds " + at,
                        s == 0.0 ? 1e-9 : 1e-6);
      expect_derivative(l.wdot_w, [&](double x) { return d.microstructure_rate(s, x); }, w, "dwdot/dw " + at);
    }
  }
}

TEST(LocalDynamics, SlopeAtTheKinkIsTheCentralDifferenceQuotient) {
  // At γ̇ = 0 the slope used is the mean of the one-sided slopes: literal 1/Γ, absolute 0,
  // positive 1/(2Γ) — what a central difference gives for every step.
  for (auto r : all_rates) {
    const LocalDynamics d = dynamics(r);
    for (double excess : {-0.1, 0.1}) {
      for (double h : {1e-3, 1e-7}) {
        EXPECT_NEAR(d.relaxation_slope(0.0, excess),
                    central_difference([&](double x) { return d.relaxation(x, excess); }, 0.0, h), 1e-9 / 2e-3)
            << to_string(r) << " excess " << excess;
      }
    }
  }
  EXPECT_DOUBLE_EQ(dynamics(RelaxationRate::positive).relaxation_slope(0.0, 0.1), 0.5 / 2e-3);
  EXPECT_DOUBLE_EQ(dynamics(RelaxationRate::absolute).relaxation_slope(0.0, 0.1), 0.0);
  // braked: the literal slope where w < bσ (the stable jammed states), absolute's where w > bσ.
  EXPECT_DOUBLE_EQ(dynamics(RelaxationRate::braked).relaxation_slope(0.0, -0.1), 1.0 / 2e-3);
  EXPECT_DOUBLE_EQ(dynamics(RelaxationRate::braked).relaxation_slope(0.0, 0.1), 0.0);
}

TEST(LocalDynamics, ParameterDerivativesAreDifferenceQuotients) {
  const double a = 0.467, b = 0.8, c = 1.3, Gamma = 2e-3;
  for (auto r : all_rates) {
    const LocalDynamics d = dynamics(r, a, b, c, Gamma);
    for (auto [s, w] : nodes) {
      const LocalSensitivities sens = d.parameter_derivatives(s, w);
      const std::string at = std::string(to_string(r)) + " s=" + std::to_string(s) + " w=" + std::to_string(w);
      // Each local quantity as a function of the four parameters.
      const auto quantities = [&](double pa, double pb, double pc, double pG) {
        const LocalDynamics e = dynamics(r, pa, pb, pc, pG);
        const LocalLinearisation l = e.linearise(s, w);
        return std::array<double, 5>{l.gdot, l.mass, l.mass_slope, l.rate, l.wdot};
      };
      const ParameterGradient* gradients[] = {&sens.gdot, &sens.mass, &sens.mass_slope, &sens.rate, &sens.wdot};
      const char* names[] = {"gdot", "mass", "mass_slope", "rate", "wdot"};
      for (int q = 0; q < 5; ++q) {
        const ParameterGradient& g = *gradients[q];
        const std::string what = std::string(names[q]) + " " + at;
        expect_derivative(g.a, [&](double x) { return quantities(x, b, c, Gamma)[q]; }, a, "d/da " + what);
        expect_derivative(g.b, [&](double x) { return quantities(a, x, c, Gamma)[q]; }, b, "d/db " + what);
        expect_derivative(g.c, [&](double x) { return quantities(a, b, x, Gamma)[q]; }, c, "d/dc " + what);
        // Γ is small: a relative step.
        const double numeric =
            (quantities(a, b, c, Gamma * (1 + 1e-6))[q] - quantities(a, b, c, Gamma * (1 - 1e-6))[q]) / (2e-6 * Gamma);
        EXPECT_NEAR(g.Gamma, numeric, 1e-6 * (1 + std::fabs(numeric))) << "d/dGamma " << what;
      }
    }
  }
}

TEST(LocalDynamics, StationaryStatesAreStationaryForEveryRate) {
  for (auto r : all_rates) {
    const LocalDynamics d = dynamics(r);
    for (double sigma : {0.05, 0.3, 1.5}) {
      const double s = odd_sqrt(sigma);
      EXPECT_NEAR(d.microstructure_rate(s, d.flowing_microstructure(sigma)), 0.0, 1e-12);
      EXPECT_NEAR(d.strain_rate(s, d.flowing_microstructure(sigma)), d.flow_curve().strain_rate(sigma), 1e-14);
      EXPECT_NEAR(d.strain_rate(s, d.jammed_microstructure(sigma)), 0.0, 1e-14);
      EXPECT_NEAR(d.microstructure_rate(s, d.jammed_microstructure(sigma)), 0.0, 1e-14);
    }
  }
}

TEST(LocalDynamics, PositiveRateFreezesTheMicrostructureWithoutForwardShear) {
  const LocalDynamics positive = dynamics(RelaxationRate::positive);
  const LocalDynamics absolute = dynamics(RelaxationRate::absolute);
  const LocalDynamics literal = dynamics(RelaxationRate::literal);
  // γ̇ < 0: positive does not relax at all, absolute relaxes towards bσ, literal away from it.
  const double s = 0.5, w = 0.4;  // γ̇ = 0.467·0.5 + 1.3/16·0.5… − 0.4 < 0, w − bσ = 0.2 > 0
  ASSERT_LT(positive.strain_rate(s, w), 0.0);
  EXPECT_EQ(positive.microstructure_rate(s, w), 0.0);
  EXPECT_EQ(positive.linearise(s, w).wdot_s, 0.0);
  EXPECT_EQ(positive.linearise(s, w).wdot_w, 0.0);
  EXPECT_LT(absolute.microstructure_rate(s, w), 0.0);
  EXPECT_GT(literal.microstructure_rate(s, w), 0.0);
  // γ̇ > 0: all three agree, values and derivatives.
  const LocalLinearisation p = positive.linearise(s, 0.05), q = absolute.linearise(s, 0.05),
                           l = literal.linearise(s, 0.05);
  ASSERT_GT(p.gdot, 0.0);
  EXPECT_EQ(p.wdot, q.wdot);
  EXPECT_EQ(p.wdot, l.wdot);
  EXPECT_EQ(p.wdot_s, l.wdot_s);
  EXPECT_EQ(p.wdot_w, l.wdot_w);
  EXPECT_EQ(q.wdot_s, l.wdot_s);
}

TEST(LocalDynamics, BrakedRateAlwaysLowersTheMicrostructureWhereTheFlowIsBackward) {
  const LocalDynamics braked = dynamics(RelaxationRate::braked);
  const LocalDynamics absolute = dynamics(RelaxationRate::absolute);
  const LocalDynamics literal = dynamics(RelaxationRate::literal);
  // γ̇ < 0 with w above bσ (where literal anti-relaxes) and below it (where absolute would raise w
  // and so drive the backward flow harder): braked lowers w in both, raising γ̇ = γ̇₀ − w.
  for (const double s : {0.2, 0.5, -0.3}) {
    for (const double w : {-0.5, 0.0, 0.4, 0.9}) {
      const double gdot = braked.strain_rate(s, w);
      if (gdot >= 0) continue;
      EXPECT_LT(braked.microstructure_rate(s, w), 0.0) << "s=" << s << " w=" << w;
      const double excess = w - 0.8 * s * std::fabs(s);
      EXPECT_DOUBLE_EQ(braked.microstructure_rate(s, w), (excess > 0 ? absolute : literal).microstructure_rate(s, w));
    }
  }
  // γ̇ > 0: braked is the literal (and absolute, positive) rate, values and derivatives.
  const LocalLinearisation b = braked.linearise(0.5, 0.05), l = literal.linearise(0.5, 0.05);
  ASSERT_GT(b.gdot, 0.0);
  EXPECT_EQ(b.wdot, l.wdot);
  EXPECT_EQ(b.wdot_s, l.wdot_s);
  EXPECT_EQ(b.wdot_w, l.wdot_w);
  // A jammed state w = γ̇₀(σ) < bσ (where γ̇(σ) < 0): braked's linearisation is literal's.
  const LocalDynamics braked_jam = dynamics(RelaxationRate::braked, 0.1), literal_jam = dynamics(RelaxationRate::literal, 0.1);
  const double sigma = 0.3, s = odd_sqrt(sigma);
  ASSERT_LT(braked_jam.flow_curve().strain_rate(sigma), 0.0);
  const LocalLinearisation bj = braked_jam.linearise(s, braked_jam.jammed_microstructure(sigma)),
                           lj = literal_jam.linearise(s, literal_jam.jammed_microstructure(sigma));
  EXPECT_EQ(bj.wdot_s, lj.wdot_s);
  EXPECT_EQ(bj.wdot_w, lj.wdot_w);
}

TEST(LocalDynamics, ChainRuleToStressGivesTheFlowCurveSlope) {
  const LocalDynamics d = dynamics(RelaxationRate::literal);
  for (double sigma : {-0.7, 0.01, 0.17, 2.0}) {
    const double s = odd_sqrt(sigma);
    EXPECT_NEAR(d.mass(s) * ds_dsigma(s), d.flow_curve().frictionless_slope(sigma),
                1e-12 * d.flow_curve().frictionless_slope(sigma));
  }
  EXPECT_TRUE(std::isfinite(ds_dsigma(0.0)));  // floored: finite at σ = 0
}

TEST(LocalDynamics, RejectsBadParameters) {
  EXPECT_THROW(LocalDynamics(FlowCurve{0.4, 1.0, 1.0}, 0.0, RelaxationRate::literal), std::invalid_argument);
  EXPECT_THROW(LocalDynamics(FlowCurve{0.4, 1.0, 1.0}, NAN, RelaxationRate::literal), std::invalid_argument);
  EXPECT_THROW(LocalDynamics(FlowCurve{0.4, 1.0, 0.0}, 1e-3, RelaxationRate::literal), std::invalid_argument);
  const ModelParameters p;
  const LocalDynamics d = LocalDynamics::at(p, 0.7975);
  EXPECT_DOUBLE_EQ(d.flow_curve().a, p.packing_law->a(0.7975));
  EXPECT_EQ(d.relaxation_rate(), p.relaxation_rate);
  EXPECT_THROW((void)LocalDynamics::at(p, 1.5), std::invalid_argument);
}

TEST(RelaxationRateNames, RoundTripAndRejectUnknownNames) {
  for (auto r : all_rates) EXPECT_EQ(parse_relaxation_rate(to_string(r)), r);
  try {
    (void)parse_relaxation_rate("forward");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'forward'"), std::string::npos) << e.what();
  }
}

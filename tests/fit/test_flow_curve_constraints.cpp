// Jammed points of a flow curve (at rest at σ > 0) enter the fit as constraints g(σ) ≤ 0, not as
// zeros: known coefficients are recovered, the constraints hold at the solution, one that binds
// is reported active, and fitting the same points as zeros would bias the fit (shown here, so
// the first test would fail if the fit did that).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "rheochaos/fit/flow_curve_fit.hpp"
#include "rheochaos/model/flow_curve.hpp"

using namespace rheochaos::fit;
using rheochaos::model::FlowCurve;

namespace {

// An s-shaped curve: with a = 0.3, b = c = 1, g(σ) < 0 for σ in about (0.116, 0.619) — where
// the material is at rest under stress control. Flowing points on both branches outside that
// window (3 % rate errors plus 5e-4, seeded noise), jammed points inside it.
const FlowCurve truth{0.3, 1.0, 1.0};

FlowCurveData s_shaped(unsigned seed, bool jammed_as_zeros) {
  FlowCurveData d;
  d.phi = 0.81;
  d.source = "synthetic s-shape";
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  const auto add = [&](double sigma, bool jammed) {
    const double g = truth.strain_rate(sigma);
    const double e = jammed ? 5e-4 : 0.03 * g + 5e-4;
    d.sigma.push_back(sigma);
    d.gdot.push_back(jammed ? (jammed_as_zeros ? 1e-9 : 0.0) : g + e * normal(rng));
    d.gdot_err.push_back(e);
    d.jammed.push_back(jammed && !jammed_as_zeros);
  };
  for (double sigma : {0.01, 0.02, 0.035, 0.05, 0.07, 0.09}) add(sigma, false);
  for (double sigma : {0.15, 0.25, 0.35, 0.45, 0.55}) add(sigma, true);
  for (double sigma : {0.7, 0.85, 1.0, 1.3, 1.6, 2.0}) add(sigma, false);
  return d;
}

double pull(const Estimate& e, double true_value) { return (e.value - true_value) / e.error; }

}  // namespace

TEST(FlowCurveConstraints, JammedPointsAreConstraintsAndTheTruthIsRecovered) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto fit = fit_flow_curves({s_shaped(seed, false)});
    ASSERT_TRUE(fit.converged) << fit.why;
    EXPECT_EQ(fit.points, 12u);
    ASSERT_EQ(fit.constraints.size(), 5u);
    EXPECT_LT(std::fabs(pull(fit.a[0], truth.a)), 3.5) << seed << ": a = " << fit.a[0].value << " ± " << fit.a[0].error;
    EXPECT_LT(std::fabs(pull(fit.b, truth.b)), 3.5) << seed << ": b = " << fit.b.value << " ± " << fit.b.error;
    EXPECT_LT(std::fabs(pull(fit.c, truth.c)), 3.5) << seed << ": c = " << fit.c.value << " ± " << fit.c.error;
    const FlowCurve fitted{fit.a[0].value, fit.b.value, fit.c.value};
    for (const auto& k : fit.constraints) {
      EXPECT_LE(k.g, 0.0) << "sigma " << k.sigma;  // the constraint holds (the truth is well inside)
      EXPECT_FALSE(k.active);
      EXPECT_DOUBLE_EQ(k.g, fitted.strain_rate(k.sigma));
    }
    EXPECT_EQ(fit.dof, 12u - 3u);  // constraints that do not bind are no equations
    EXPECT_LT(fit.chi2_dof, 3.0);
  }
}

TEST(FlowCurveConstraints, TheSamePointsFittedAsZerosBiasTheFit) {
  // What the constraint treatment avoids: the jammed points as data γ̇ = 0 ± 5e-4 pull g up to 0
  // in the window (there g is as low as −0.046), so a moves by many of its errors.
  int biased = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const auto zeros = fit_flow_curves({s_shaped(seed, true)});
    EXPECT_TRUE(zeros.constraints.empty());
    if (std::fabs(pull(zeros.a[0], truth.a)) > 5.0 || zeros.chi2_dof > 10.0) ++biased;
  }
  EXPECT_EQ(biased, 5);
}

TEST(FlowCurveConstraints, AConstraintThatBindsIsActiveAndHeld) {
  // Flowing points of a monotonic curve (a = 0.45: g > 0 everywhere, its minimum 0.037 near
  // σ = 1/3) and one jammed point at σ = 1/3: the data alone would put g(1/3) well above 0, so
  // the constraint binds; the fit holds it within its tolerance and counts it in the dof.
  const FlowCurve monotonic{0.45, 1.0, 1.0};
  FlowCurveData d;
  d.phi = 0.8;
  for (double sigma : {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.8, 1.2, 2.0}) {
    d.sigma.push_back(sigma);
    d.gdot.push_back(monotonic.strain_rate(sigma));
    d.gdot_err.push_back(0.03 * monotonic.strain_rate(sigma));
    d.jammed.push_back(false);
  }
  d.sigma.push_back(1.0 / 3.0);
  d.gdot.push_back(0.0);
  d.gdot_err.push_back(0.0);  // a constraint's errors are not used
  d.jammed.push_back(true);
  auto free = d;
  free.sigma.pop_back();
  free.gdot.pop_back();
  free.gdot_err.pop_back();
  free.jammed.pop_back();
  const auto unconstrained = fit_flow_curves({free});
  const auto fit = fit_flow_curves({d});
  ASSERT_TRUE(fit.converged) << fit.why;
  ASSERT_EQ(fit.constraints.size(), 1u);
  const auto& k = fit.constraints[0];
  EXPECT_GT(FlowCurve(unconstrained.a[0].value, unconstrained.b.value, unconstrained.c.value).strain_rate(1.0 / 3.0), 0.03);
  EXPECT_TRUE(k.active);
  EXPECT_EQ(fit.active_constraints, 1u);
  EXPECT_GT(fit.constraint_tolerance, 0.0);
  EXPECT_LE(k.g, 0.01 * fit.constraint_tolerance) << "violated by " << k.g / fit.constraint_tolerance << " tolerances";
  EXPECT_EQ(fit.dof, 9u - 3u + 1u);
  EXPECT_GT(fit.chi2, unconstrained.chi2 + 10.0);  // the constraint costs: the data disagree with it
  EXPECT_TRUE(fit.warnings.empty() || fit.warnings.front().find("violated") == std::string::npos);
}

TEST(FlowCurveConstraints, JammedPointsAreRecognisedByTheDocumentedRule) {
  FlowCurveData d = s_shaped(1, false);
  d.jammed.clear();
  // Unflagged rates 0 are refused with the way to flag them.
  try {
    (void)fit_flow_curves({d});
    FAIL() << "accepted unflagged jammed points";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--jammed-below"), std::string::npos) << e.what();
  }
  EXPECT_EQ(d.mark_jammed_below(1e-6), 5u);  // the rule: rate ≤ threshold
  EXPECT_EQ(d.jammed_count(), 5u);
  EXPECT_EQ(d.mark_jammed_below(1e-6), 0u);  // idempotent
  EXPECT_EQ(fit_flow_curves({d}).constraints.size(), 5u);
  // A jammed point whose errors were not estimated (NaN) is kept: its errors are not used.
  d.gdot_err[7] = std::nan("");
  EXPECT_EQ(d.drop_unestimated_errors(), 0u);
  d.gdot_err[0] = std::nan("");
  EXPECT_EQ(d.drop_unestimated_errors(), 1u);
  EXPECT_EQ(d.jammed.size(), d.size());
  EXPECT_EQ(d.jammed_count(), 5u);
  // Too few flowing points: the jammed ones are no data.
  FlowCurveData few;
  few.sigma = {0.1, 0.2, 0.3, 0.4};
  few.gdot = {0.1, 0.0, 0.0, 0.3};
  few.jammed = {false, true, true, false};
  try {
    (void)fit_flow_curves({few});
    FAIL() << "accepted 2 flowing points for 3 parameters";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2 points (flowing; the 2 jammed ones are constraints"), std::string::npos)
        << e.what();
  }
  FlowCurveFitSettings bad;
  bad.constraint_tolerance = -1.0;
  EXPECT_THROW((void)fit_flow_curves({s_shaped(1, false)}, bad), std::invalid_argument);
}

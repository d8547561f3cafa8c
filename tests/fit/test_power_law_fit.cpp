// The a(φ) power law from per-φ flow-curve fits: known packings recovered, errors that cover
// the truth at the stated rate, and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "rheochaos/fit/power_law_fit.hpp"
#include "rheochaos/model/flow_curve.hpp"
#include "rheochaos/model/packing_law.hpp"

using namespace rheochaos::fit;
using rheochaos::model::FlowCurve;
using rheochaos::model::PowerLawPacking;

namespace {

// Flow curves at `phis` from the package's default law (b = c = 1) with 3 % rate errors.
std::vector<FlowCurveData> curves(const std::vector<double>& phis, unsigned seed) {
  const auto law = PowerLawPacking::paper_default();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<FlowCurveData> data;
  for (double phi : phis) {
    const FlowCurve truth{law.a(phi), 1.0, 1.0};
    FlowCurveData d;
    d.phi = phi;
    d.source = "phi " + std::to_string(phi);
    for (int i = 0; i < 24; ++i) {
      // 0.02 … 3, flowing points only (γ̇ > 0.01), as a rate-controlled scan sees them.
      const double sigma = 0.02 * std::pow(150.0, i / 23.0);
      if (truth.strain_rate(sigma) < 0.01) continue;
      const double e = 0.03 * truth.strain_rate(sigma);
      d.sigma.push_back(sigma);
      d.gdot.push_back(truth.strain_rate(sigma) + (seed == 0 ? 0.0 : e * normal(rng)));
      d.gdot_err.push_back(e);
    }
    data.push_back(d);
  }
  return data;
}

const std::vector<double> phis{0.77, 0.78, 0.79, 0.80, 0.81};

}  // namespace

TEST(PowerLawFit, RecoversTheDefaultLawsPackingsFromExactData) {
  const auto flow = fit_flow_curves(curves(phis, 0));
  ASSERT_TRUE(flow.converged) << flow.why;
  const auto fit = fit_power_law(flow);
  ASSERT_TRUE(fit.converged) << fit.why;
  const auto law = PowerLawPacking::paper_default();
  EXPECT_NEAR(fit.phi_eta.value, 0.819, 1e-7);
  EXPECT_NEAR(fit.beta.value, law.beta(), 1e-5);
  EXPECT_NEAR(fit.phi_c.value, 0.795, 1e-7);
  EXPECT_NEAR(fit.phi_sigma.value, 0.8003, 1e-7);
  EXPECT_NEAR(fit.a(0.7975), law.a(0.7975), 1e-8);
  EXPECT_EQ(fit.dof, 2u);
  EXPECT_TRUE(fit.warnings.empty()) << fit.warnings.front();
}

TEST(PowerLawFit, PropagatedErrorsOfThePackingsCoverTheTruth) {
  constexpr int seeds = 200;
  std::vector<double> pulls_eta, pulls_c;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const auto fit = fit_power_law(fit_flow_curves(curves(phis, seed)));
    ASSERT_TRUE(fit.converged) << seed << ": " << fit.why;
    pulls_eta.push_back((fit.phi_eta.value - 0.819) / fit.phi_eta.error);
    pulls_c.push_back((fit.phi_c.value - 0.795) / fit.phi_c.error);
  }
  for (const auto* pulls : {&pulls_eta, &pulls_c}) {
    double mean = 0, var = 0;
    for (double p : *pulls) mean += p / seeds;
    for (double p : *pulls) var += (p - mean) * (p - mean) / (seeds - 1);
    EXPECT_NEAR(std::sqrt(var), 1.0, 0.15);
    EXPECT_NEAR(mean, 0.0, 3.0 / std::sqrt(seeds));
  }
}

TEST(PowerLawFit, RefusesTooFewOrUnknownPackings) {
  EXPECT_THROW((void)fit_power_law(fit_flow_curves(curves({0.78, 0.79}, 0))), std::invalid_argument);
  auto unknown = curves(phis, 0);
  unknown[1].phi = std::nan("");
  EXPECT_THROW((void)fit_power_law(fit_flow_curves(unknown)), std::invalid_argument);
  EXPECT_THROW((void)fit_power_law(fit_flow_curves(curves({0.78, 0.79, 0.79}, 0))), std::invalid_argument);
}

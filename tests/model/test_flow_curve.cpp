#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rheochaos/model/flow_curve.hpp"

using rheochaos::model::FlowCurve;
using rheochaos::model::NegativeStress;

namespace {

double central_difference(const auto& f, double x, double h = 1e-6) { return (f(x + h) - f(x - h)) / (2 * h); }

}  // namespace

TEST(FlowCurve, MatchesTheConstitutiveLaw) {
  const FlowCurve fc{0.5, 1.0, 1.0};
  for (double sigma : {1e-4, 0.01, 0.17, 0.5, 3.0}) {
    EXPECT_DOUBLE_EQ(fc.strain_rate(sigma), 0.5 * std::sqrt(sigma) - sigma + sigma * sigma);
    EXPECT_DOUBLE_EQ(fc.frictionless_strain_rate(sigma), 0.5 * std::sqrt(sigma) + sigma * sigma);
    EXPECT_DOUBLE_EQ(fc.stationary_microstructure(sigma), sigma);
  }
}

TEST(FlowCurve, SlopesAreDerivatives) {
  const FlowCurve fc{0.467, 0.8, 1.3};
  for (double sigma : {0.01, 0.1, 0.17, 0.6, 2.0}) {
    EXPECT_NEAR(fc.strain_rate_slope(sigma), central_difference([&](double x) { return fc.strain_rate(x); }, sigma),
                1e-7 * (1 + std::fabs(fc.strain_rate_slope(sigma))));
    EXPECT_NEAR(fc.frictionless_slope(sigma),
                central_difference([&](double x) { return fc.frictionless_strain_rate(x); }, sigma),
                1e-7 * (1 + fc.frictionless_slope(sigma)));
  }
}

TEST(FlowCurve, CurvatureIsTheDerivativeOfTheSlopeOnBothSides) {
  const FlowCurve fc{0.467, 0.8, 1.3};
  for (double sigma : {-0.6, -0.05, 0.01, 0.1, 0.17, 0.6, 2.0}) {
    const double curvature = fc.strain_rate_curvature(sigma);
    EXPECT_NEAR(curvature, central_difference([&](double x) { return fc.strain_rate_slope(x); }, sigma),
                1e-6 * (1 + std::fabs(curvature)))
        << sigma;
  }
}

TEST(FlowCurve, OddVariableFormAgreesAndIsRegularAtZero) {
  const FlowCurve fc{0.467, 1.0, 1.0};
  for (double s : {-1.2, -0.3, 0.0, 0.2, 0.41, 1.5}) {
    const double sigma = rheochaos::model::odd_square(s);
    EXPECT_NEAR(fc.frictionless_strain_rate_s(s), fc.frictionless_strain_rate(sigma), 1e-14);
    EXPECT_NEAR(rheochaos::model::odd_sqrt(sigma), s, 1e-15);
    EXPECT_NEAR(fc.frictionless_slope_s(s),
                central_difference([&](double x) { return fc.frictionless_strain_rate_s(x); }, s), 1e-6);
  }
  EXPECT_DOUBLE_EQ(fc.frictionless_slope_s(0.0), fc.a);  // bounded mass factor at σ = 0
}

TEST(FlowCurve, OddExtensionIsAntisymmetric) {
  const FlowCurve fc{0.3, 1.0, 2.0, NegativeStress::odd_extension};
  for (double sigma : {1e-3, 0.2, 1.7}) {
    EXPECT_DOUBLE_EQ(fc.frictionless_strain_rate(-sigma), -fc.frictionless_strain_rate(sigma));
    EXPECT_DOUBLE_EQ(fc.strain_rate(-sigma), -fc.strain_rate(sigma));
    EXPECT_DOUBLE_EQ(fc.frictionless_slope(-sigma), fc.frictionless_slope(sigma));
  }
}

TEST(FlowCurve, LiteralFormRejectsNegativeStress) {
  const FlowCurve fc{0.3, 1.0, 1.0, NegativeStress::reject};
  EXPECT_THROW((void)fc.strain_rate(-0.1), std::domain_error);
  EXPECT_NO_THROW((void)fc.strain_rate(0.1));
  EXPECT_THROW((void)fc.strain_rate(std::nan("")), std::invalid_argument);
}

TEST(FlowCurve, ValidationNamesTheCoefficient) {
  try {
    FlowCurve{0.3, 1.0, -1.0}.validate();
    FAIL() << "c < 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("c = -1"), std::string::npos) << e.what();
  }
  EXPECT_THROW((FlowCurve{0.3, -0.5, 1.0}.validate()), std::invalid_argument);
  EXPECT_THROW((FlowCurve{std::nan(""), 1.0, 1.0}.validate()), std::invalid_argument);
}

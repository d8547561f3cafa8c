#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "rheochaos/model/critical_coefficients.hpp"
#include "rheochaos/model/model_parameters.hpp"
#include "rheochaos/model/packing_law.hpp"

using namespace rheochaos::model;

TEST(PowerLawPacking, DefaultHitsTheCriticalAndYieldValues) {
  const auto law = PowerLawPacking::paper_default();
  EXPECT_DOUBLE_EQ(law.a(0.795), critical_a(1.0, 1.0));
  EXPECT_NEAR(law.a(0.8003), critical_a(1.0, 1.0) / std::sqrt(2.0), 1e-14);
  EXPECT_EQ(law.a(0.819), 0.0);
  EXPECT_EQ(law.a(0.83), 0.0);  // clipped beyond φ_η
  EXPECT_NEAR(law.beta(), 1.3889, 1e-4);
}

TEST(PowerLawPacking, IsDecreasing) {
  const auto law = PowerLawPacking::paper_default(0.7, 1.4);
  double previous = law.a(0.70);
  for (double phi = 0.701; phi < 0.819; phi += 0.001) {
    const double a = law.a(phi);
    EXPECT_LT(a, previous) << phi;
    previous = a;
  }
}

TEST(PowerLawPacking, RejectsBadParametersAndPhi) {
  EXPECT_THROW(PowerLawPacking(0.5, 0.82, 0.80, 1.0), std::invalid_argument);
  EXPECT_THROW(PowerLawPacking(-0.5, 0.79, 0.80, 1.0), std::invalid_argument);
  const auto law = PowerLawPacking::paper_default();
  EXPECT_THROW((void)law.a(1.2), std::invalid_argument);
  EXPECT_THROW((void)law.a(std::nan("")), std::invalid_argument);
  EXPECT_THROW((void)PowerLawPacking::exponent_for_yield_point(0.795, 0.83, 0.819), std::invalid_argument);
}

TEST(ConstantPacking, IsTheSameAtEveryPhiAndRejectsBadValues) {
  const ConstantPacking law(0.3);
  for (double phi : {0.0, 0.5, 0.795, 0.83, 1.0}) EXPECT_EQ(law.a(phi), 0.3) << phi;
  EXPECT_EQ(ConstantPacking(0.0).a(0.8), 0.0);
  EXPECT_THROW((void)law.a(1.2), std::invalid_argument);
  EXPECT_THROW((void)law.a(std::nan("")), std::invalid_argument);
  EXPECT_THROW(ConstantPacking(-0.1), std::invalid_argument);
  EXPECT_THROW(ConstantPacking(std::nan("")), std::invalid_argument);
  ModelParameters p;
  p.packing_law = std::make_shared<ConstantPacking>(0.25);
  EXPECT_EQ(p.flow_curve(0.81).a, 0.25);
}

TEST(TabulatedPacking, InterpolatesThroughThePointsMonotonically) {
  const TabulatedPacking law({0.78, 0.79, 0.80, 0.81, 0.82}, {0.8, 0.6, 0.4, 0.15, 0.0});
  EXPECT_DOUBLE_EQ(law.a(0.79), 0.6);
  EXPECT_DOUBLE_EQ(law.a(0.81), 0.15);
  double previous = law.a(0.78);
  for (double phi = 0.7801; phi <= 0.82; phi += 1e-4) {
    const double a = law.a(phi);
    EXPECT_LE(a, previous + 1e-15) << "overshoot at phi = " << phi;
    previous = a;
  }
  EXPECT_THROW((void)law.a(0.83), std::invalid_argument);
}

TEST(TabulatedPacking, RejectsBadTables) {
  EXPECT_THROW(TabulatedPacking({0.78, 0.79}, {0.8, 0.6}), std::invalid_argument);
  EXPECT_THROW(TabulatedPacking({0.78, 0.79, 0.785}, {0.8, 0.6, 0.5}), std::invalid_argument);
  EXPECT_THROW(TabulatedPacking({0.78, 0.79, 0.80}, {0.8, 0.6}), std::invalid_argument);
}

TEST(ModelParameters, ValidatesGamma) {
  ModelParameters p;
  p.Gamma = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p.Gamma = 1e-3;
  EXPECT_NO_THROW(p.validate());
  EXPECT_NEAR(p.flow_curve(0.795).a, critical_a(1, 1), 1e-15);
}

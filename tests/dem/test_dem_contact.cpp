// Unit tests of the contact-law parts and their closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "rheochaos/dem/contact_law.hpp"

namespace rheochaos::dem {

TEST(DemContactLaw, NormalSpringDashpotUsesReducedMass) {
  const NormalSpringDashpot law{2.0, 0.5, false};
  EXPECT_DOUBLE_EQ(law.force(0.1, -0.2, 0.5), 2.0 * 0.1 + 0.5 * 0.5 * 0.2);
  // separating fast: attractive unless clipped
  EXPECT_LT(law.force(0.01, 1.0, 0.5), 0.0);
  const NormalSpringDashpot clipped{2.0, 0.5, true};
  EXPECT_EQ(clipped.force(0.01, 1.0, 0.5), 0.0);
}

TEST(DemContactLaw, TangentialSpringBelowCoulombLimitIsElastic) {
  const TangentialCundallStrack law{1.0, 0.0, 2.0};
  double xi = 0.0;
  bool sliding = true;
  const double f = law.force(xi, 0.1, 0.5, 1.0, 0.5, sliding);
  EXPECT_FALSE(sliding);
  EXPECT_DOUBLE_EQ(xi, 0.05);
  EXPECT_DOUBLE_EQ(f, -0.05);
}

TEST(DemContactLaw, TangentialForceTruncatedAndSpringRescaled) {
  const TangentialCundallStrack law{1.0, 1.0, 0.5};
  double xi = 3.0;
  bool sliding = false;
  const double fn = 2.0, vt = 0.4, meff = 0.5, dt = 0.1;
  const double f = law.force(xi, vt, meff, fn, dt, sliding);
  EXPECT_TRUE(sliding);
  EXPECT_DOUBLE_EQ(std::fabs(f), 0.5 * fn);
  EXPECT_LT(f, 0.0);  // opposes the spring stretched along +t
  // the rescaled spring reproduces the truncated force
  EXPECT_NEAR(-1.0 * xi - 1.0 * meff * vt, f, 1e-15);
  // attractive normal force: the limit uses |F_n|
  double xi2 = 3.0;
  const double f2 = law.force(xi2, 0.0, meff, -2.0, dt, sliding);
  EXPECT_DOUBLE_EQ(std::fabs(f2), 1.0);
}

TEST(DemContactLaw, ClosedFormHarmonicLimit) {
  // no damping: t_c = π sqrt(m_eff/k), e = 1 in both conventions
  for (bool clip : {false, true}) {
    const auto p = closed_form_collision(2.0, 0.0, 0.5, clip);
    EXPECT_NEAR(p.contact_time, std::numbers::pi * 0.5, 1e-14);
    EXPECT_NEAR(p.restitution, 1.0, 1e-14);
  }
}

TEST(DemContactLaw, ClosedFormRejectsOverdampedAndBadInput) {
  EXPECT_THROW((void)closed_form_collision(1.0, 10.0, 0.5), std::invalid_argument);
  EXPECT_THROW((void)closed_form_collision(-1.0, 1.0, 0.5), std::invalid_argument);
  ContactParameters c;
  c.mu = -0.1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.mu = 2.0;
  EXPECT_NO_THROW(c.validate());
}

}  // namespace rheochaos::dem

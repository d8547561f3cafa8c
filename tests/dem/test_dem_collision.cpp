// Validation: a two-disk head-on collision simulated with the full DEM (pair list, contact
// law, velocity Verlet) against the closed form, for several (k, η), masses, radii and both
// contact-end conventions; and the paper's appendix table, whose one inconsistent entry the
// test identifies.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "rheochaos/dem/protocols.hpp"

namespace rheochaos::dem {
namespace {

struct Case {
  double k, eta, m1, m2, r1, r2;
};

}  // namespace

TEST(DemCollision, SimulatedRestitutionAndDurationMatchClosedForm) {
  const std::vector<Case> cases{{1, 1, 1, 1, 0.5, 0.5},   {1, 0.5, 1, 1, 0.35, 0.45}, {1, 0.1, 1, 1, 0.4, 0.4},
                                {0.5, 1, 1, 1, 0.5, 0.35}, {2, 1, 1, 1, 0.45, 0.5},   {10, 1, 1, 1, 0.5, 0.5},
                                {3, 0.7, 1, 3, 0.5, 0.5},  {1, 0, 1, 1, 0.5, 0.5},    {5, 2.5, 2, 0.5, 0.3, 0.6}};
  for (const auto& c : cases) {
    for (bool clip : {false, true}) {
      CollisionSettings s;
      s.contact.k_n = c.k;
      s.contact.eta_n = c.eta;
      s.contact.clip_attractive = clip;
      s.mass1 = c.m1;
      s.mass2 = c.m2;
      s.radius1 = c.r1;
      s.radius2 = c.r2;
      const auto sim = simulate_collision(s);
      const auto exact = closed_form_collision(c.k, c.eta, sim.m_eff, clip);
      const std::string label = "k=" + std::to_string(c.k) + " eta=" + std::to_string(c.eta) +
                                " m_eff=" + std::to_string(sim.m_eff) + " clip=" + std::to_string(clip);
      // 2000 steps per contact: velocity Verlet with half-step velocities in the dashpot is
      // first order in dt for the damping; relative error ~ 1e-4..5e-4 here
      EXPECT_NEAR(sim.restitution, exact.restitution, 1e-3 * exact.restitution) << label;
      EXPECT_NEAR(sim.contact_time, exact.contact_time, 1e-3 * exact.contact_time) << label;
    }
  }
}

TEST(DemCollision, ErrorShrinksWithTimeStep) {
  CollisionSettings s;
  s.contact.k_n = 2.0;
  s.contact.eta_n = 1.0;
  const auto exact = closed_form_collision(2.0, 1.0, 0.5);
  s.steps_per_contact = 200;
  const double coarse = std::fabs(simulate_collision(s).restitution - exact.restitution);
  s.steps_per_contact = 2000;
  const double fine = std::fabs(simulate_collision(s).restitution - exact.restitution);
  EXPECT_LT(fine, 0.2 * coarse);
}

// The paper's appendix table (k, η, ε_n, t) in the printed digits.
TEST(DemCollision, PaperTableHasExactlyOneInconsistentEntry) {
  struct Row {
    double k, eta, e, t, e_tol, t_tol;  // tolerance: half a unit of the last printed digit
  };
  const std::vector<Row> table{{1, 1, 0.305, 2.375, 5e-4, 5e-4}, {1, 0.5, 0.569, 2.26, 5e-4, 5e-3},
                               {1, 0.1, 0.895, 2.22, 5e-4, 5e-3}, {0.5, 1, 0.163, 3.63, 5e-4, 5e-3},
                               {2, 1, 0.44, 1.4, 5e-3, 5e-2},     {10, 1, 0.7, 0.7, 5e-2, 5e-2}};
  std::vector<std::size_t> inconsistent;
  for (std::size_t r = 0; r < table.size(); ++r) {
    const auto& row = table[r];
    // the default law: dashpot scaled with m_eff = 1/2, contact ends at δ = 0
    const auto exact = closed_form_collision(row.k, row.eta, 0.5, false);
    CollisionSettings s;
    s.contact.k_n = row.k;
    s.contact.eta_n = row.eta;
    const auto sim = simulate_collision(s);
    const bool e_ok = std::fabs(exact.restitution - row.e) <= row.e_tol;
    const bool t_ok = std::fabs(exact.contact_time - row.t) <= row.t_tol;
    // the module's simulation agrees with the closed form either way
    EXPECT_NEAR(sim.restitution, exact.restitution, 1e-3);
    EXPECT_NEAR(sim.contact_time, exact.contact_time, 2e-3);
    if (!(e_ok && t_ok)) {
      inconsistent.push_back(r);
      // it is the collision time that is off; the restitution of that row is consistent
      EXPECT_TRUE(e_ok) << "row " << r;
      EXPECT_GT(std::fabs(exact.contact_time - row.t), 0.2) << "row " << r;
    }
  }
  ASSERT_EQ(inconsistent.size(), 1u);
  EXPECT_EQ(inconsistent[0], 4u);  // k = 2, η = 1: the law gives t = 1.622, not 1.4
  const auto k2 = closed_form_collision(2.0, 1.0, 0.5, false);
  EXPECT_NEAR(k2.contact_time, 1.6223, 1e-4);
  EXPECT_NEAR(k2.restitution, 0.4443, 1e-4);
}

TEST(DemCollision, TableUsesTheDeltaZeroConvention) {
  // with the attractive force clipped (contact over when F_n = 0) the first row would read
  // e = 0.401, t = 1.828 instead of 0.305, 2.375
  const auto clipped = closed_form_collision(1.0, 1.0, 0.5, true);
  EXPECT_GT(std::fabs(clipped.restitution - 0.305), 0.05);
  EXPECT_GT(std::fabs(clipped.contact_time - 2.375), 0.3);
  // and without the m_eff scaling of the dashpot (F = −η v_n, m_eff = 1/2) neither
  const double w = std::sqrt(2.0 - 1.0);  // ω0² = 2k, γ = η/(2 m_eff) = 1
  EXPECT_GT(std::fabs(std::acos(-1.0) / w - 2.375), 0.5);
}

// Settings that would never end (10^30 steps per contact) or send the disks through each other
// (an approach faster than the spring can stop) are refused, naming the value.
TEST(DemCollision, RefusesEndlessOrPassingThroughCollisions) {
  CollisionSettings s;
  s.steps_per_contact = 1e30;
  try {
    (void)simulate_collision(s);
    FAIL() << "1e30 steps per contact accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("steps per contact = 1e+30"), std::string::npos) << e.what();
  }
  s = CollisionSettings{};
  s.speed = 1e30;
  try {
    (void)simulate_collision(s);
    FAIL() << "speed 1e30 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("speed = 1e+30"), std::string::npos) << e.what();
  }
  s.speed = 0.5;  // overlap up to 0.5/sqrt(2) = 0.35 < 0.5: fine
  EXPECT_GT(simulate_collision(s).restitution, 0.0);
}

}  // namespace rheochaos::dem

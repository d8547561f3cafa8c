// Unit tests: cell/Verlet list against brute force (also across the sheared boundary), the
// Lees–Edwards images, forces from the list against an independent all-pairs evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "rheochaos/dem/neighbor_list.hpp"
#include "rheochaos/dem/protocols.hpp"
#include "rheochaos/dem/simulation.hpp"

namespace rheochaos::dem {
namespace {

std::set<std::pair<unsigned, unsigned>> pair_set(const PairList& l) {
  std::set<std::pair<unsigned, unsigned>> s;
  for (std::size_t q = 0; q < l.size(); ++q) s.emplace(l.first[q], l.second[q]);
  return s;
}

Packing small_packing(std::size_t n, double phi, std::uint64_t seed) {
  PackingSettings s;
  s.particles = n;
  s.phi = phi;
  s.seed = seed;
  return prepare_packing(s);
}

}  // namespace

TEST(DemNeighbors, CellListMatchesBruteForceForAnyShift) {
  const auto pk = small_packing(600, 0.78, 3);
  for (double shift : {0.0, 0.37, 3.1, 0.5 * pk.box.lx, pk.box.lx - 0.2}) {
    Box box = pk.box;
    box.shift = shift;
    PairList cells, brute;
    NeighborStats stats;
    build_pair_list(pk.particles, box, 0.3, cells, stats);
    ASSERT_TRUE(stats.used_cells);
    build_pair_list_brute_force(pk.particles, box, 0.3, brute);
    EXPECT_EQ(pair_set(cells), pair_set(brute)) << "shift " << shift;
    EXPECT_GT(cells.size(), 600u);
  }
}

TEST(DemNeighbors, IncidenceListsCoverEveryPairTwice) {
  const auto pk = small_packing(300, 0.8, 4);
  PairList l;
  NeighborStats stats;
  build_pair_list(pk.particles, pk.box, 0.3, l, stats);
  ASSERT_EQ(l.offsets.back(), 2 * l.size());
  std::vector<int> seen(l.size(), 0);
  for (std::size_t i = 0; i < pk.particles.size(); ++i) {
    for (auto s = l.offsets[i]; s < l.offsets[i + 1]; ++s) {
      const auto q = l.incident[s] >> 1;
      const bool is_second = (l.incident[s] & 1u) != 0;
      EXPECT_EQ(is_second ? l.second[q] : l.first[q], i);
      ++seen[q];
    }
  }
  for (int c : seen) EXPECT_EQ(c, 2);
}

TEST(DemLeesEdwards, ImageSeparationAndVelocityJump) {
  Box box{10.0, 8.0, true, 2.5, 0.1};
  // j just below the top, i just above the bottom: i's image sits above j at x_i + shift
  const auto g = minimum_image(box, 1.0, 0.2, 3.3, 7.9);
  EXPECT_NEAR(g.dy, 0.2 + 8.0 - 7.9, 1e-12);
  EXPECT_NEAR(g.dx, 1.0 + 2.5 - 3.3, 1e-12);
  EXPECT_NEAR(g.dvx, 0.1 * 8.0, 1e-15);
  // antisymmetric
  const auto h = minimum_image(box, 3.3, 7.9, 1.0, 0.2);
  EXPECT_NEAR(h.dx, -g.dx, 1e-12);
  EXPECT_NEAR(h.dy, -g.dy, 1e-12);
  EXPECT_NEAR(h.dvx, -g.dvx, 1e-15);
  // x wrap through the shift
  const auto w = minimum_image(box, 9.8, 0.1, 2.0, 7.8);
  EXPECT_NEAR(w.dx, 9.8 + 2.5 - 2.0 - 10.0, 1e-12);
}

TEST(DemLeesEdwards, CrossingTheBoundaryKeepsNeighbourGeometryContinuous) {
  // two disks in contact straddling y = ly in a sheared cell: stepping moves the upper one
  // through the boundary; the pair separation and relative velocity change only smoothly.
  Particles p;
  const double ly = 8.0;
  p.add(4.0, ly - 0.02, 0.5);
  p.add(4.0 + 0.3, ly - 0.02 - 0.9, 0.5);
  p.vy[0] = 0.5;
  Box box{10.0, ly, true, 1.7, 0.05};
  p.vx[0] = 0.05 * p.y[0];
  p.vx[1] = 0.05 * p.y[1];
  SimulationSettings s;
  s.dt = 0.01;
  s.contact.mu = 0.0;
  Simulation sim(p, box, s);
  const auto sep = [&] {
    const auto& q = sim.particles();
    return minimum_image(sim.box(), q.x[0], q.y[0], q.x[1], q.y[1]);
  };
  auto before = sep();
  const double rel_vx_before = sim.particles().vx[0] - sim.particles().vx[1];
  bool crossed = false;
  for (int k = 0; k < 20; ++k) {
    sim.step();
    const auto now = sep();
    EXPECT_LT(std::hypot(now.dx - before.dx, now.dy - before.dy), 0.02) << "step " << k;
    before = now;
    if (sim.particles().y[0] < 1.0) crossed = true;
  }
  ASSERT_TRUE(crossed);
  // after the crossing the lab velocity jumped by −rate·ly, the relative velocity did not
  const auto& q = sim.particles();
  const auto g = sep();
  EXPECT_NEAR(q.vx[0] - q.vx[1] + g.dvx, rel_vx_before, 0.05);
}

TEST(DemNeighbors, ListForcesMatchIndependentAllPairsForces) {
  // frictionless (μ = 0) so the force is F_n n only; random velocities exercise the dashpot
  auto pk = small_packing(500, 0.83, 5);
  Box box = pk.box;
  box.shift = 4.2;
  box.rate = 0.01;
  Particles p = pk.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 0.01 * std::sin(3.0 * static_cast<double>(i));
    p.vy[i] = 0.01 * std::cos(5.0 * static_cast<double>(i));
    p.radius[i] *= 1.01;  // make contacts
  }
  SimulationSettings s;
  s.contact.mu = 0.0;
  Simulation sim(p, box, s);
  ASSERT_TRUE(sim.uses_cell_list());
  const auto& q = sim.particles();
  std::vector<double> fx(p.size(), 0.0), fy(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      // replicate the images explicitly (no minimum_image): 3×3 copies of j
      for (int iy = -1; iy <= 1; ++iy) {
        for (int ix = -2; ix <= 2; ++ix) {
          const double xj = q.x[j] + iy * box.shift + ix * box.lx;
          const double yj = q.y[j] + iy * box.ly;
          const double vxj = q.vx[j] + iy * box.rate * box.ly;
          const double dx = q.x[i] - xj, dy = q.y[i] - yj;
          const double r = std::hypot(dx, dy);
          const double rs = q.radius[i] + q.radius[j];
          if (r >= rs) continue;
          const double nx = dx / r, ny = dy / r;
          const double vn = (q.vx[i] - vxj) * nx + (q.vy[i] - q.vy[j]) * ny;
          const double fn = (rs - r) - 0.5 * vn;
          fx[i] += fn * nx;
          fy[i] += fn * ny;
        }
      }
    }
  }
  int contacts = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_NEAR(q.fx[i], fx[i], 1e-12) << i;
    EXPECT_NEAR(q.fy[i], fy[i], 1e-12) << i;
    if (fx[i] != 0.0) ++contacts;
  }
  EXPECT_GT(contacts, 400);
}

}  // namespace rheochaos::dem

#include "rheochaos/dem/fields.hpp"

namespace rheochaos::dem {

TEST(DemFields, CoarseGrainedFieldsAverageToTheGlobalStress) {
  auto pk = small_packing(800, 0.8, 9);
  SimulationSettings s;
  s.threads = 1;
  Simulation sim(pk.particles, pk.box, s);
  sim.set_shear_rate(0.05, true);
  sim.run(400);
  const auto m = sim.measure();
  const auto prof = gradient_profiles(sim, 8);
  double sig = 0.0, pres = 0.0;
  for (std::size_t b = 0; b < prof.y.size(); ++b) {
    sig += prof.sigma_xy[b] / 8.0;
    pres += prof.pressure[b] / 8.0;
  }
  EXPECT_NEAR(sig, m.sigma_xy, 1e-12 * (1.0 + std::fabs(m.sigma_xy)));
  EXPECT_NEAR(pres, m.pressure, 1e-12);
  // the mean velocity profile follows the imposed rate
  double slope = 0.0;
  for (double g : prof.gamma_dot) slope += g / 8.0;
  EXPECT_NEAR(slope, 0.05, 0.02);
  const auto map = stress_map(sim, 6, 5);
  double msig = 0.0;
  for (double v : map.sigma_xy) msig += v / 30.0;
  EXPECT_NEAR(msig, m.sigma_xy, 1e-12 * (1.0 + std::fabs(m.sigma_xy)));
  EXPECT_THROW((void)gradient_profiles(sim, 1), std::invalid_argument);
}

}  // namespace rheochaos::dem

// The DEM's own thread team (one Simulation on 2 and 3 OpenMP threads): the same bits as on one
// thread through every path that runs a team — run(n) segments (each thread evaluating the pairs
// that span two ranges itself, the boundary disks' published lines, the per-step barrier), step(),
// compute_forces(), the neighbour build and re-sorts. Under ThreadSanitizer (CI's tsan stage) the
// team's fork, join and OpenMP barriers are annotated (src/dem/team_sync.hpp), so that a race in
// the run(n) loop's own synchronisation is reported.
#include <gtest/gtest.h>

#include <vector>

#include "rheochaos/dem/protocols.hpp"

using namespace rheochaos;

namespace {

struct Trajectory {
  std::vector<double> x, y, vx, omega, fx, torque, xi, pair_fx;
  std::uint64_t builds = 0, sorts = 0;
  double sigma_xy = 0.0;
};

Trajectory run(const dem::Packing& pk, int threads) {
  dem::SimulationSettings s;
  s.threads = threads;
  s.sort_every = 40;
  dem::Simulation sim(pk.particles, pk.box, s);
  sim.set_shear_rate(0.2, true);  // a rebuild every ~10 steps
  sim.run(1);
  sim.run(57);
  for (int k = 0; k < 3; ++k) sim.step();
  sim.compute_forces();
  sim.run(43);
  const auto& p = sim.particles();
  return {p.x, p.y, p.vx, p.omega, p.fx, p.torque, sim.pairs().xi, sim.pairs().fx,
          sim.neighbor_builds(), sim.sorts(), sim.measure().sigma_xy};
}

}  // namespace

TEST(DemTeam, TwoAndThreeThreadsGiveTheBitsOfOne) {
  dem::PackingSettings ps;
  ps.particles = 600;
  ps.phi = 0.8;
  ps.seed = 5;
  const auto pk = dem::prepare_packing(ps);
  const Trajectory one = run(pk, 1);
  EXPECT_GT(one.builds, 8u);
  EXPECT_EQ(one.sorts, 3u);  // at construction and steps 40, 80
  for (int threads : {2, 3}) {
    const Trajectory t = run(pk, threads);
    EXPECT_EQ(t.x, one.x) << threads;
    EXPECT_EQ(t.y, one.y) << threads;
    EXPECT_EQ(t.vx, one.vx) << threads;
    EXPECT_EQ(t.omega, one.omega) << threads;
    EXPECT_EQ(t.fx, one.fx) << threads;
    EXPECT_EQ(t.torque, one.torque) << threads;
    EXPECT_EQ(t.xi, one.xi) << threads;
    EXPECT_EQ(t.pair_fx, one.pair_fx) << threads;
    EXPECT_EQ(t.builds, one.builds) << threads;
    EXPECT_EQ(t.sigma_xy, one.sigma_xy) << threads;
  }
}

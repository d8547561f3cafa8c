// Per-disk stresses (dem::particle_stresses): their area-weighted sum is the coarse-grained
// stress of one map cell — the global stress of measure() in a sheared periodic box, and the
// free layer's in the walls geometry — and a disk without contacts carries only its kinetic
// stress.
#include <gtest/gtest.h>

#include <cmath>

#include "rheochaos/dem/fields.hpp"
#include "rheochaos/dem/particle_stress.hpp"
#include "rheochaos/dem/protocols.hpp"

namespace rheochaos::dem {
namespace {

struct Sums {
  double sigma_xy = 0.0, pressure = 0.0, area = 0.0;
};

Sums free_sums(const ParticleStresses& s) {
  Sums out;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (s.group[i] != Group::free) continue;
    out.sigma_xy += s.area[i] * s.sigma_xy[i];
    out.pressure += s.area[i] * s.pressure[i];
    out.area += s.area[i];
  }
  return out;
}

Packing packing(std::size_t n, double phi) {
  PackingSettings s;
  s.particles = n;
  s.phi = phi;
  s.seed = 5;
  return prepare_packing(s);
}

}  // namespace

TEST(DemParticleStress, AreaWeightedSumIsTheGlobalStressOfAShearedBox) {
  const auto pk = packing(400, 0.82);
  SimulationSettings settings;
  settings.threads = 1;
  Simulation sim(pk.particles, pk.box, settings);
  sim.set_shear_rate(0.05, true);
  sim.run(300);
  const auto m = sim.measure();
  const auto s = particle_stresses(sim);
  ASSERT_EQ(s.x.size(), 400u);
  EXPECT_EQ(s.time, sim.time());
  const auto sum = free_sums(s);
  const double area = sim.box().lx * sim.box().ly;
  EXPECT_NEAR(sum.area, area, 1e-9 * area);
  ASSERT_GT(std::fabs(m.sigma_xy), 1e-6);  // a stress to compare
  EXPECT_NEAR(sum.sigma_xy / area, m.sigma_xy, 1e-12 * std::fabs(m.sigma_xy));
  EXPECT_NEAR(sum.pressure / area, m.pressure, 1e-12 * m.pressure);
  // the disks differ: a map of them is not uniform
  double lo = s.sigma_xy[0], hi = s.sigma_xy[0];
  for (double v : s.sigma_xy) lo = std::fmin(lo, v), hi = std::fmax(hi, v);
  EXPECT_LT(lo, 0.0);
  EXPECT_GT(hi, 2.0 * m.sigma_xy);
}

TEST(DemParticleStress, WallsGeometryMatchesTheOneCellStressMap) {
  const auto walls = make_wall_geometry(packing(300, 0.82), WallSetup{});
  SimulationSettings settings;
  settings.threads = 1;
  Simulation sim(walls.particles, walls.box, settings);
  WallDrive drive;
  drive.enabled = true;
  drive.sigma = 0.02;
  sim.set_wall_drive(drive);
  sim.run(300);
  const auto s = particle_stresses(sim.snapshot());
  const auto map = stress_map(sim, 1, 1);
  const double area = map.dx * map.dy;
  const auto sum = free_sums(s);
  EXPECT_NEAR(sum.area, area, 1e-9 * area);
  ASSERT_GT(std::fabs(map.sigma_xy[0]), 1e-6);
  EXPECT_NEAR(sum.sigma_xy / area, map.sigma_xy[0], 1e-12 * std::fabs(map.sigma_xy[0]));
  EXPECT_NEAR(sum.pressure / area, map.pressure[0], 1e-12 * map.pressure[0]);
  bool layers = false;  // frozen and wall disks are reported too
  for (auto g : s.group) layers = layers || g != Group::free;
  EXPECT_TRUE(layers);
}

TEST(DemParticleStress, ALoneDiskCarriesOnlyItsKineticStress) {
  Particles p;
  p.add(1.0, 1.0, 0.5);
  p.add(3.0, 3.0, 0.5);
  p.vx[0] = 0.3;
  p.vy[0] = -0.2;
  Simulation sim(std::move(p), Box{6.0, 6.0, true, 0.0, 0.0}, SimulationSettings{});
  const auto s = particle_stresses(sim);
  const double a = 36.0 / 2.0;  // two equal disks share the box
  EXPECT_NEAR(s.area[0], a, 1e-12);
  EXPECT_NEAR(s.sigma_xy[0], -(0.3 * -0.2) / a, 1e-15);
  EXPECT_NEAR(s.pressure[0], 0.5 * (0.09 + 0.04) / a, 1e-15);
  EXPECT_EQ(s.sigma_xy[1], 0.0);
  EXPECT_EQ(s.pressure[1], 0.0);
}

}  // namespace rheochaos::dem

// Integration tests of the DEM dynamics: energy conservation, Coulomb limit, contact history
// across rebuilds, thread independence, checkpoint/restore, shear stress sign, preparation,
// bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "rheochaos/dem/protocol_runs.hpp"
#include "rheochaos/dem/protocols.hpp"

namespace rheochaos::dem {
namespace {

Packing packing(std::size_t n, double phi, std::uint64_t seed) {
  PackingSettings s;
  s.particles = n;
  s.phi = phi;
  s.seed = seed;
  return prepare_packing(s);
}

Simulation sheared(const Packing& pk, double rate, int threads = 1, double mu = 2.0,
                   std::uint64_t sort_every = SimulationSettings{}.sort_every) {
  SimulationSettings s;
  s.threads = threads;
  s.contact.mu = mu;
  s.sort_every = sort_every;
  Simulation sim(pk.particles, pk.box, s);
  sim.set_shear_rate(rate, true);
  return sim;
}

}  // namespace

TEST(DemDynamics, EnergyConservedWithoutDampingAndFriction) {
  auto pk = packing(400, 0.82, 11);
  Particles p = pk.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.vx[i] = 0.05 * std::sin(1.7 * static_cast<double>(i));
    p.vy[i] = 0.05 * std::cos(2.3 * static_cast<double>(i));
  }
  SimulationSettings s;
  s.contact.eta_n = 0.0;
  s.contact.eta_t = 0.0;
  s.contact.mu = 0.0;
  s.dt = 0.02;
  Simulation sim(p, pk.box, s);
  const auto m0 = sim.measure();
  const double e0 = m0.kinetic_energy + m0.elastic_energy;
  double worst = 0.0;
  for (int k = 0; k < 40; ++k) {
    sim.run(50);
    const auto m = sim.measure();
    worst = std::max(worst, std::fabs(m.kinetic_energy + m.elastic_energy - e0) / e0);
  }
  EXPECT_GT(sim.measure().contacts, 100u);
  EXPECT_LT(worst, 2e-3);
}

TEST(DemDynamics, CoulombLimitRespectedAndReached) {
  const auto pk = packing(800, 0.8, 12);
  auto sim = sheared(pk, 0.05, 1, 0.3);
  sim.run(1500);
  const auto& l = sim.pairs();
  const auto& p = sim.particles();
  int sliding = 0, contacts = 0;
  for (std::size_t q = 0; q < l.size(); ++q) {
    if (l.state[q] == 0) continue;
    ++contacts;
    const auto g = minimum_image(sim.box(), p.x[l.first[q]], p.y[l.first[q]], p.x[l.second[q]], p.y[l.second[q]]);
    const double r = std::hypot(g.dx, g.dy);
    const double fn = (l.fx[q] * g.dx + l.fy[q] * g.dy) / r;
    EXPECT_LE(std::fabs(l.ft[q]), 0.3 * std::fabs(fn) * (1.0 + 1e-12));
    if (l.state[q] == 2) {
      ++sliding;
      EXPECT_NEAR(std::fabs(l.ft[q]), 0.3 * std::fabs(fn), 1e-12 * (1.0 + std::fabs(fn)));
    }
  }
  EXPECT_GT(contacts, 200);
  EXPECT_GT(sliding, 0);
  EXPECT_NEAR(sim.measure().sliding_fraction, static_cast<double>(sliding) / contacts, 1e-12);
}

TEST(DemDynamics, ContactHistorySurvivesRebuilds) {
  const auto pk = packing(600, 0.8, 13);
  auto a = sheared(pk, 0.02);
  auto b = sheared(pk, 0.02);
  a.run(300);
  b.run(300);
  // history of every active contact is kept by an explicit rebuild
  std::map<std::pair<unsigned, unsigned>, double> before;
  for (std::size_t q = 0; q < b.pairs().size(); ++q) {
    if (b.pairs().state[q] != 0) before[{b.pairs().first[q], b.pairs().second[q]}] = b.pairs().xi[q];
  }
  ASSERT_GT(before.size(), 100u);
  int nonzero = 0;
  b.rebuild_neighbors();
  for (std::size_t q = 0; q < b.pairs().size(); ++q) {
    const auto it = before.find({b.pairs().first[q], b.pairs().second[q]});
    if (it == before.end()) continue;
    EXPECT_EQ(b.pairs().xi[q], it->second);
    if (it->second != 0.0) ++nonzero;
    before.erase(it);
  }
  EXPECT_TRUE(before.empty());
  EXPECT_GT(nonzero, 50);
  // a run rebuilding after every step follows the same trajectory bit for bit
  for (int k = 0; k < 200; ++k) {
    a.step();
    b.step();
    b.rebuild_neighbors();
  }
  EXPECT_GT(b.neighbor_builds(), a.neighbor_builds() + 150);
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    ASSERT_EQ(a.particles().x[i], b.particles().x[i]) << i;
    ASSERT_EQ(a.particles().omega[i], b.particles().omega[i]) << i;
  }
}

TEST(DemDynamics, ResultsIndependentOfThreadCount) {
  // bit-identical, re-sorting every 50 steps included (documented: no tolerance)
  const auto pk = packing(1000, 0.8, 14);
  auto one = sheared(pk, 0.01, 1, 2.0, 50);
  auto two = sheared(pk, 0.01, 2, 2.0, 50);
  one.run(200);
  two.run(200);
  EXPECT_EQ(one.sorts(), 5u);  // at construction and steps 50, 100, 150, 200
  for (std::size_t i = 0; i < pk.particles.size(); ++i) {
    ASSERT_EQ(one.particles().x[i], two.particles().x[i]);
    ASSERT_EQ(one.particles().vy[i], two.particles().vy[i]);
    ASSERT_EQ(one.particles().omega[i], two.particles().omega[i]);
  }
  EXPECT_EQ(one.pairs().xi, two.pairs().xi);
  EXPECT_EQ(one.measure().sigma_xy, two.measure().sigma_xy);
}

TEST(DemDynamics, RunOfManyStepsEqualsSingleStepsBitForBit) {
  // run(n) keeps one team of threads between rebuilds (the kick and drift of the waiting
  // particles by another thread than their pass); step() does not. Across rebuilds (γ̇ = 0.2: every ~10 steps) and
  // re-sorts (every 40), on one and two threads, and with run() split at odd places.
  const auto pk = packing(600, 0.8, 17);
  for (int threads : {1, 2}) {
    auto fused = sheared(pk, 0.2, threads, 2.0, 40);
    auto single = sheared(pk, 0.2, threads, 2.0, 40);
    fused.run(1);
    fused.run(97);
    fused.run(102);
    for (int k = 0; k < 200; ++k) single.step();
    EXPECT_GT(fused.neighbor_builds(), 20u);
    EXPECT_EQ(fused.neighbor_builds(), single.neighbor_builds());
    EXPECT_EQ(fused.sorts(), single.sorts());
    EXPECT_EQ(fused.sorts(), 6u);  // at construction and steps 40, 80, …, 200
    EXPECT_EQ(fused.time(), single.time());
    EXPECT_EQ(fused.strain(), single.strain());
    EXPECT_EQ(fused.box().shift, single.box().shift);
    for (std::size_t i = 0; i < pk.particles.size(); ++i) {
      ASSERT_EQ(fused.particles().x[i], single.particles().x[i]) << threads;
      ASSERT_EQ(fused.particles().y[i], single.particles().y[i]) << threads;
      ASSERT_EQ(fused.particles().vx[i], single.particles().vx[i]) << threads;
      ASSERT_EQ(fused.particles().omega[i], single.particles().omega[i]) << threads;
      ASSERT_EQ(fused.particles().fx[i], single.particles().fx[i]) << threads;
    }
    EXPECT_EQ(fused.pairs().xi, single.pairs().xi);
    EXPECT_EQ(fused.pairs().fx, single.pairs().fx);
    // the rebuild decision that follows depends on the tracked displacements
    const Snapshot a = fused.snapshot(), b = single.snapshot();
    EXPECT_EQ(a.disp_x, b.disp_x);
    EXPECT_EQ(a.shift_since_build, b.shift_since_build);
    fused.run(30);
    for (int k = 0; k < 30; ++k) single.step();
    EXPECT_EQ(fused.neighbor_builds(), single.neighbor_builds());
    EXPECT_EQ(fused.measure().sigma_xy, single.measure().sigma_xy);
  }
}

TEST(DemDynamics, DiskForcesAreThePairForcesSummedInPairOrder) {
  // The pass accumulates every disk's force over its pairs in increasing pair order (the threads'
  // boundary disks from the stored pair forces), and the pair forces of run()'s last step are
  // stored: summing the stored pair forces over each disk's incidence list in that order gives
  // the disk's force and torque bit for bit, on 1, 2 and 3 threads alike; compute_forces() twice
  // gives what it gives once (the sums start from zero).
  const auto pk = packing(600, 0.8, 21);
  std::vector<double> fx_one;
  for (int threads : {1, 2, 3}) {
    auto sim = sheared(pk, 0.05, threads, 2.0, 40);
    sim.run(57);  // across re-sorts (steps 40) and rebuilds
    EXPECT_GE(sim.sorts(), 2u);
    for (int pass = 0; pass < 3; ++pass) {
      if (pass > 0) sim.compute_forces();
      const Particles& p = sim.particles();
      const PairList& pl = sim.pairs();
      std::size_t loaded = 0;
      for (std::size_t i = 0; i < p.size(); ++i) {
        double sx = 0.0, sy = 0.0, st = 0.0;
        for (std::uint32_t s = pl.offsets[i]; s < pl.offsets[i + 1]; ++s) {
          const std::uint32_t q = pl.incident[s] >> 1;
          if (pl.incident[s] & 1u) {
            sx -= pl.fx[q];
            sy -= pl.fy[q];
          } else {
            sx += pl.fx[q];
            sy += pl.fy[q];
          }
          st += pl.ft[q];
        }
        ASSERT_EQ(p.fx[i], sx) << threads << " " << pass << " " << i;
        ASSERT_EQ(p.fy[i], sy) << threads << " " << pass << " " << i;
        ASSERT_EQ(p.torque[i], -p.radius[i] * st) << threads << " " << pass << " " << i;
        if (sx != 0.0) ++loaded;
      }
      EXPECT_GT(loaded, p.size() / 2);  // forces, not zeros on both sides
    }
    if (threads == 1) {
      fx_one = sim.particles().fx;
    } else {
      EXPECT_EQ(sim.particles().fx, fx_one) << threads;
    }
  }
}

namespace {

// A packing in scrambled order with unique masses (identity of a particle after re-sorts).
Packing scrambled(std::size_t n, std::uint64_t seed) {
  const Packing pk = packing(n, 0.8, seed);
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<std::uint32_t>((k * 7919) % n);
  Packing out = pk;
  out.particles.permute(order);
  for (std::size_t k = 0; k < n; ++k) {
    out.particles.mass[k] = 1.0 + 1e-3 * static_cast<double>(k) / static_cast<double>(n);
    out.particles.inertia[k] = 0.5 * out.particles.mass[k] * out.particles.radius[k] * out.particles.radius[k];
  }
  return out;
}

std::map<double, std::size_t> by_mass(const Particles& p) {
  std::map<double, std::size_t> where;
  for (std::size_t i = 0; i < p.size(); ++i) where[p.mass[i]] = i;
  return where;
}

}  // namespace

TEST(DemSorting, ResortPermutesStateAndKeepsContactHistoryBitForBit) {
  const auto pk = scrambled(600, 31);
  auto sim = sheared(pk, 0.02, 1, 2.0, 0);
  sim.run(200);
  EXPECT_EQ(sim.sorts(), 0u);
  const Particles before = sim.particles();
  const PairList pairs_before = sim.pairs();
  const Measurement m_before = sim.measure();
  const auto order = sim.sort_particles();
  ASSERT_EQ(order.size(), before.size());
  const Particles& after = sim.particles();
  for (std::size_t k = 0; k < order.size(); ++k) {
    ASSERT_EQ(after.x[k], before.x[order[k]]);
    ASSERT_EQ(after.vx[k], before.vx[order[k]]);
    ASSERT_EQ(after.omega[k], before.omega[order[k]]);
    ASSERT_EQ(after.mass[k], before.mass[order[k]]);
    ASSERT_EQ(after.fy[k], before.fy[order[k]]);
  }
  // every pair keeps ξ, state and its force (on the new `first`) exactly
  std::map<std::pair<double, double>, std::size_t> old_pairs;
  for (std::size_t q = 0; q < pairs_before.size(); ++q) {
    old_pairs[{before.mass[pairs_before.first[q]], before.mass[pairs_before.second[q]]}] = q;
  }
  ASSERT_EQ(sim.pairs().size(), pairs_before.size());
  int swapped = 0, history = 0;
  for (std::size_t q = 0; q < sim.pairs().size(); ++q) {
    ASSERT_LT(sim.pairs().first[q], sim.pairs().second[q]);
    if (q > 0) {
      ASSERT_LT(std::make_pair(sim.pairs().first[q - 1], sim.pairs().second[q - 1]),
                std::make_pair(sim.pairs().first[q], sim.pairs().second[q]));
    }
    const double a = after.mass[sim.pairs().first[q]], b = after.mass[sim.pairs().second[q]];
    auto it = old_pairs.find({a, b});
    double sign = 1.0;
    if (it == old_pairs.end()) {
      it = old_pairs.find({b, a});
      sign = -1.0;
      ++swapped;
    }
    ASSERT_NE(it, old_pairs.end());
    const std::size_t o = it->second;
    ASSERT_EQ(sim.pairs().xi[q], pairs_before.xi[o]);
    ASSERT_EQ(sim.pairs().state[q], pairs_before.state[o]);
    ASSERT_EQ(sim.pairs().fx[q], sign * pairs_before.fx[o]);
    ASSERT_EQ(sim.pairs().ft[q], pairs_before.ft[o]);
    if (pairs_before.xi[o] != 0.0) ++history;
  }
  EXPECT_GT(swapped, 100);
  EXPECT_GT(history, 100);
  // the incidence lists are those of the renumbered list: each particle's pairs, increasing
  const PairList& l = sim.pairs();
  ASSERT_EQ(l.offsets.size(), after.size() + 1);
  for (std::size_t i = 0; i < after.size(); ++i) {
    std::vector<std::uint32_t> expected;
    for (std::size_t q = 0; q < l.size(); ++q) {
      if (l.first[q] == i) expected.push_back(static_cast<std::uint32_t>(q << 1));
      if (l.second[q] == i) expected.push_back(static_cast<std::uint32_t>(q << 1 | 1u));
    }
    const std::vector<std::uint32_t> listed(l.incident.begin() + l.offsets[i], l.incident.begin() + l.offsets[i + 1]);
    ASSERT_EQ(listed, expected) << i;
  }
  // the measured state is the same but for the order of the sums
  const Measurement m_after = sim.measure();
  EXPECT_EQ(m_after.contacts, m_before.contacts);
  EXPECT_NEAR(m_after.sigma_xy, m_before.sigma_xy, 1e-12 * std::fabs(m_before.sigma_xy));
  EXPECT_NEAR(m_after.pressure, m_before.pressure, 1e-12 * m_before.pressure);
}

TEST(DemSorting, RunSortedEvery20StepsEqualsUnsortedRunToRoundOff) {
  const auto pk = scrambled(600, 32);
  auto plain = sheared(pk, 0.02, 1, 2.0, 0);
  auto sorted = sheared(pk, 0.02, 1, 2.0, 20);
  double worst_sigma = 0.0, worst_x = 0.0;
  for (int k = 0; k < 6; ++k) {
    plain.run(50);
    sorted.run(50);
    const auto a = plain.measure(), b = sorted.measure();
    EXPECT_EQ(a.contacts, b.contacts);
    worst_sigma = std::max(worst_sigma, std::fabs(a.sigma_xy - b.sigma_xy) / std::fabs(a.sigma_xy));
    EXPECT_NEAR(a.kinetic_energy, b.kinetic_energy, 1e-9 * a.kinetic_energy);
  }
  EXPECT_EQ(sorted.sorts(), 16u);
  EXPECT_EQ(plain.sorts(), 0u);
  const auto where = by_mass(sorted.particles());
  std::size_t moved = 0;
  for (std::size_t i = 0; i < plain.particles().size(); ++i) {
    const std::size_t k = where.at(plain.particles().mass[i]);
    if (k != i) ++moved;
    worst_x = std::max(worst_x, std::fabs(plain.particles().x[i] - sorted.particles().x[k]));
    worst_x = std::max(worst_x, std::fabs(plain.particles().vy[i] - sorted.particles().vy[k]));
  }
  EXPECT_GT(moved, 500u);           // the sorted run really reordered the particles
  EXPECT_LT(worst_sigma, 1e-9);     // σ_xy agrees to round-off (amplified over 300 steps)
  EXPECT_LT(worst_x, 1e-10);
}

TEST(DemDynamics, RestoredSnapshotContinuesBitForBit) {
  const auto pk = packing(500, 0.8, 15);
  auto a = sheared(pk, 0.02, 1, 2.0, 100);  // re-sorts at steps 200, 300, 400 after the snapshot
  a.run(150);
  const Snapshot snap = a.snapshot();
  a.run(250);
  SimulationSettings s;
  s.threads = 1;
  s.sort_every = 100;
  Simulation b(pk.particles, pk.box, s);  // different state, then restored
  b.restore(snap);
  b.run(250);
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.box().shift, b.box().shift);
  EXPECT_EQ(b.sorts(), 1u + 3u);  // its construction, then 200, 300, 400
  for (std::size_t i = 0; i < pk.particles.size(); ++i) {
    ASSERT_EQ(a.particles().x[i], b.particles().x[i]);
    ASSERT_EQ(a.particles().vx[i], b.particles().vx[i]);
    ASSERT_EQ(a.particles().omega[i], b.particles().omega[i]);
  }
}

TEST(DemDynamics, ShearStressPositiveForPositiveRateAndFlipsSign) {
  const auto pk = packing(800, 0.8, 16);
  for (double rate : {0.02, -0.02}) {
    dem::Run<ShearProtocol> run;
    run.system.configuration = pk;
    run.numerics.threads = 1;
    run.output.sample_every = 10;
    run.protocol.rate = rate;
    run.protocol.strain = 0.6;
    run.protocol.transient_strain = 0.2;
    const auto r = run_shear(run).result;
    EXPECT_GT(r.pressure.mean, 0.0);
    EXPECT_GT(r.sigma_xy.mean * rate, 0.0) << rate;
    EXPECT_GT(std::fabs(r.sigma_xy.mean), 3.0 * r.sigma_xy.error);
    EXPECT_GT(r.coordination, 1.0);
  }
}

TEST(DemPreparation, ReproducibleAndWithoutLargeOverlaps) {
  const auto a = packing(500, 0.8, 21);
  const auto b = packing(500, 0.8, 21);
  const auto c = packing(500, 0.8, 22);
  ASSERT_EQ(a.particles.size(), 500u);
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_NE(a.particles.x, c.particles.x);
  EXPECT_LT(a.max_overlap, 1e-3);
  EXPECT_NO_THROW(check_configuration(a.particles, a.box, 1e-3));
  double area = 0.0;
  int count[4] = {0, 0, 0, 0};
  for (double r : a.particles.radius) {
    area += std::acos(-1.0) * r * r;
    const int k = static_cast<int>(std::lround((2.0 * r - 0.7) / 0.1));
    ASSERT_GE(k, 0);
    ASSERT_LE(k, 3);
    ++count[k];
  }
  EXPECT_NEAR(area / (a.box.lx * a.box.ly), 0.8, 1e-12);
  for (int k : count) EXPECT_EQ(k, 125);
}

TEST(DemBadInput, ClearErrors) {
  EXPECT_THROW((void)packing(400, 0.95, 1), std::invalid_argument);  // beyond close packing
  EXPECT_THROW((void)packing(400, 0.88, 1), std::invalid_argument);  // beyond jamming: overlaps remain
  EXPECT_THROW((void)packing(3, 0.5, 1), std::invalid_argument);     // box smaller than the particles
  const auto pk = packing(300, 0.8, 2);
  SimulationSettings s;
  s.dt = 1.0;  // t_c = 2.37: too coarse
  try {
    Simulation sim(pk.particles, pk.box, s);
    ADD_FAILURE() << "dt accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("2.37"), std::string::npos) << e.what();
  }
  s.dt = 0.05;
  s.contact.mu = -1.0;
  EXPECT_THROW(Simulation(pk.particles, pk.box, s), std::invalid_argument);
  Particles overlapping = pk.particles;
  overlapping.x[1] = overlapping.x[0] + 0.1;
  overlapping.y[1] = overlapping.y[0];
  EXPECT_THROW(check_configuration(overlapping, pk.box, 0.05), std::invalid_argument);
  Particles one;
  one.add(0.5, 0.5, 0.5);
  s.contact.mu = 2.0;
  EXPECT_THROW(Simulation(one, Box{0.8, 0.8, true, 0.0, 0.0}, s), std::invalid_argument);
}

}  // namespace rheochaos::dem

namespace rheochaos::dem {

TEST(DemDynamics, FeedbackStressControlHoldsTheTargetStress) {
  dem::Run<FeedbackProtocol> run;
  run.system.configuration = packing(400, 0.8, 17);
  run.numerics.threads = 1;
  run.output.sample_every = 20;
  const double target = 0.02;
  run.protocol.sigma = base::Drive::constant(target);
  run.protocol.t_end = 300.0;
  run.protocol.feedback_time = 2.0;
  run.protocol.initial_rate = 0.005;
  const auto outcome = run_feedback(run);
  const auto& samples = outcome.state.samples;
  ASSERT_GT(samples.size(), 100u);
  double sig = 0.0, rate = 0.0;
  int n = 0;
  for (std::size_t k = samples.size() / 2; k < samples.size(); ++k) {
    sig += samples[k].sigma_xy;
    rate += samples[k].gamma_dot;
    ++n;
  }
  sig /= n;
  rate /= n;
  EXPECT_NEAR(sig, target, 0.1 * target);
  EXPECT_GT(rate, 0.005);  // the stress needs a faster flow than the start
  EXPECT_NEAR(outcome.result.sigma_xy.mean, target, 0.1 * target);  // the protocol's own window average
}

}  // namespace rheochaos::dem

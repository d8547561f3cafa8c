// Independent runs on std::threads in one process — what a sweep does — give exactly the
// results of the same runs done one after the other: no shared mutable state in the model,
// the integrators or the DEM. Built under ThreadSanitizer in CI (label `threads`; OpenMP code
// runs with one thread there, since TSan cannot see libgomp's barriers).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "rheochaos/dem/protocols.hpp"
#include "rheochaos/pde/integrator.hpp"

using namespace rheochaos;

namespace {

struct PdeResult {
  std::vector<double> final_state;
  double mean_gdot = 0.0;
  long steps = 0;
};

pde::Run pde_run(double sigma0, pde::IntegratorKind integrator) {
  pde::Run run;
  run.grid.scheme = pde::Scheme::fd2;  // pinned (the former default scheme)
  run.problem.drive = base::Drive::constant(sigma0);
  run.grid.points = 41;
  run.output.t_end = 20.0;
  run.solver.integrator = integrator;
  return run;
}

PdeResult run_pde(const pde::Run& run) {
  const auto summary = pde::integrate(run);
  return {summary.final_state.unknowns, summary.statistics.mean_gdot, summary.stats.steps};
}

std::vector<double> dem_final_positions(std::uint64_t seed) {
  dem::PackingSettings packing;
  packing.particles = 120;
  packing.phi = 0.8;
  packing.seed = seed;
  const auto pk = dem::prepare_packing(packing);
  dem::SimulationSettings settings;
  settings.threads = 1;
  dem::Simulation sim(pk.particles, pk.box, settings);
  sim.set_shear_rate(1e-2, true);
  sim.run(300);
  auto x = sim.particles().x;
  x.insert(x.end(), sim.particles().y.begin(), sim.particles().y.end());
  return x;
}

}  // namespace

TEST(ParallelRuns, PdeRunsOnTwoThreadsEqualSerialRuns) {
  const std::vector<pde::Run> runs{pde_run(0.12, pde::IntegratorKind::cvode),
                                           pde_run(0.20, pde::IntegratorKind::ida),
                                           pde_run(0.17, pde::IntegratorKind::cvode),
                                           pde_run(0.25, pde::IntegratorKind::ida)};
  std::vector<PdeResult> serial;
  for (const auto& run : runs) serial.push_back(run_pde(run));

  std::vector<PdeResult> parallel(runs.size());
  {
    std::vector<std::jthread> workers;
    for (std::size_t w = 0; w < 2; ++w) {
      workers.emplace_back([&, w] {
        for (std::size_t i = w; i < runs.size(); i += 2) parallel[i] = run_pde(runs[i]);
      });
    }
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    EXPECT_EQ(parallel[i].final_state, serial[i].final_state) << "run " << i;
    EXPECT_EQ(parallel[i].mean_gdot, serial[i].mean_gdot) << "run " << i;
    EXPECT_EQ(parallel[i].steps, serial[i].steps) << "run " << i;
  }
}

TEST(ParallelRuns, DemSimulationsOnTwoThreadsEqualSerialOnes) {
  const std::vector<std::uint64_t> seeds{3, 4};
  std::vector<std::vector<double>> serial;
  for (auto seed : seeds) serial.push_back(dem_final_positions(seed));
  std::vector<std::vector<double>> parallel(seeds.size());
  {
    std::vector<std::jthread> workers;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      workers.emplace_back([&, i] { parallel[i] = dem_final_positions(seeds[i]); });
    }
  }
  for (std::size_t i = 0; i < seeds.size(); ++i) EXPECT_EQ(parallel[i], serial[i]) << "seed " << seeds[i];
}

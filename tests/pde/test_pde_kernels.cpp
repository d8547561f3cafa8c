// The optimised vector/linear-solver layer against SUNDIALS' own on the paper's L = 10 case
// (φ = 0.7975, Γ = 1e-3, σ₀ = 0.1773, 200 points, fd2, walls, rtol 1e-6, atol 1e-9, seed 1):
// the states agree to the integration tolerance over the first time units, and the long-time
// mean and standard deviation of ⟨γ̇⟩ agree within their statistical errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pde_test_support.hpp"
#include "rheochaos/base/statistics.hpp"

namespace {

using namespace pde_test;

pde::Run paper_case(ode::Kernels kernels, pde::IntegratorKind integrator = pde::IntegratorKind::cvode) {
  pde::Run run;
  run.problem.phi = 0.7975;
  run.problem.model.Gamma = 1e-3;
  run.problem.drive = base::Drive::constant(0.1773);
  run.grid.length = 10;
  run.grid.points = 200;
  run.grid.scheme = pde::Scheme::fd2;
  run.solver.rtol = 1e-6;
  run.solver.atol = 1e-9;
  run.solver.integrator = integrator;
  run.solver.kernels = kernels;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  return run;
}

// Largest |a − b| over the outputs, in units of the local tolerance rtol·|b| + atol.
double difference_in_tolerances(const Recorder& a, const Recorder& b, const pde::SolverSettings& s) {
  double worst = 0;
  for (std::size_t k = 0; k < a.t.size(); ++k)
    for (std::size_t i = 0; i < a.unknowns[k].size(); ++i) {
      const double u = b.unknowns[k][i];
      worst = std::max(worst, std::fabs(a.unknowns[k][i] - u) / (s.rtol * std::fabs(u) + s.atol));
    }
  return worst;
}

TEST(OptimisedKernels, StatesAgreeWithSundialsToTheIntegrationError) {
  // Over t ≤ 3 (every 0.05): the optimised run differs from SUNDIALS' own by no more than the
  // latter's integration error (against rtol 1e-10), and is as accurate.
  for (auto integrator : {pde::IntegratorKind::cvode, pde::IntegratorKind::ida}) {
    auto run = paper_case(ode::Kernels::optimised, integrator);
    run.output.t_end = 3;
    run.output.interval = 0.05;
    Recorder optimised, reference, exact;
    (void)pde::integrate(run, {&optimised});
    run.solver.kernels = ode::Kernels::sundials;
    (void)pde::integrate(run, {&reference});
    auto tight = run;
    tight.solver.rtol = 1e-10;
    tight.solver.atol = 1e-13;
    (void)pde::integrate(tight, {&exact});
    ASSERT_EQ(optimised.t.size(), reference.t.size());
    ASSERT_EQ(optimised.t.size(), exact.t.size());
    const double between = difference_in_tolerances(optimised, reference, run.solver);
    const double error_reference = difference_in_tolerances(reference, exact, run.solver);
    const double error_optimised = difference_in_tolerances(optimised, exact, run.solver);
    EXPECT_LT(between, 2 * error_reference) << pde::to_string(integrator);
    EXPECT_LT(error_optimised, 2 * error_reference) << pde::to_string(integrator);
    std::printf("%s: optimised vs sundials %.3g, sundials error %.3g, optimised error %.3g (tolerances)\n",
                std::string(pde::to_string(integrator)).c_str(), between, error_reference, error_optimised);
  }
}

struct Moments {
  base::BlockAverage mean;
  double std = 0, std_error = 0;
};

// ⟨γ̇⟩(t) over the second half, in 10 blocks: the mean with its block error, and the standard
// deviation with the spread of the blocks' standard deviations as its error.
Moments moments(const Recorder& r, double t_half) {
  std::vector<double> samples;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= t_half) samples.push_back(r.mean_gdot[k]);
  Moments m;
  const std::size_t blocks = 10, length = samples.size() / blocks;
  m.mean = base::block_average(samples, blocks);
  base::RunningStatistics all, block_stds;
  for (double s : samples) all.add(s);
  for (std::size_t b = 0; b < blocks; ++b) {
    base::RunningStatistics block;
    for (std::size_t i = b * length; i < (b + 1) * length; ++i) block.add(samples[i]);
    block_stds.add(block.standard_deviation());
  }
  m.std = all.standard_deviation();
  m.std_error = std::sqrt(block_stds.sample_variance() / static_cast<double>(blocks));
  return m;
}

TEST(OptimisedKernels, LongTimeStatisticsAgreeWithSundials) {
  auto run = paper_case(ode::Kernels::optimised);
  run.output.t_end = 300;
  run.output.interval = 0.25;
  Recorder optimised, reference;
  const auto fast = pde::integrate(run, {&optimised});
  run.solver.kernels = ode::Kernels::sundials;
  const auto slow = pde::integrate(run, {&reference});
  const Moments a = moments(optimised, 150), b = moments(reference, 150);
  ASSERT_TRUE(std::isfinite(a.mean.error) && std::isfinite(b.mean.error));
  const double mean_error = std::hypot(a.mean.error, b.mean.error);
  const double std_error = std::hypot(a.std_error, b.std_error);
  EXPECT_LT(std::fabs(a.mean.mean - b.mean.mean), 2 * mean_error) << a.mean.mean << " vs " << b.mean.mean;
  EXPECT_LT(std::fabs(a.std - b.std), 2 * std_error) << a.std << " vs " << b.std;
  // Speed from cheaper steps, not looser ones: the step counts agree within 5 %.
  EXPECT_NEAR(static_cast<double>(fast.stats.steps), static_cast<double>(slow.stats.steps), 0.05 * static_cast<double>(slow.stats.steps));
}

}  // namespace

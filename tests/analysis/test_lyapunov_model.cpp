// Lyapunov exponents of the σ–w model: a fixed point against the eigenvalues of its Jacobian,
// the zero exponent of a limit cycle, and Liouville's Σλ = ⟨tr J⟩ for the full spectrum.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/pde/integrator.hpp"

namespace {

using namespace rheochaos;

pde::Run paper_run(double sigma0, int points) {
  pde::Run run;  // φ = 0.7975, Γ = 1e-3, L = 10, walls, fd2
  run.grid.scheme = pde::Scheme::fd2;  // pinned (the former default scheme)
  run.problem.drive = rheochaos::base::Drive::constant(sigma0);
  run.grid.points = points;
  run.solver.rtol = 1e-6;
  run.solver.atol = 1e-9;
  return run;
}

analysis::LyapunovSettings fixed_time(int exponents, double transient, double time) {
  analysis::LyapunovSettings s;
  s.exponents = exponents;
  s.transient = transient;
  s.max_time = time;
  s.relative_tolerance = 0;
  s.absolute_tolerance = 0;
  return s;
}

// σ₀ = 0.05 is below the unstable window: stationary flow is a stable fixed point, and the
// exponents are the largest real parts of the Jacobian's eigenvalues there.
TEST(LyapunovModel, FixedPointExponentsAreJacobianEigenvalues) {
  const auto run = paper_run(0.05, 21);
  const auto r = analysis::lyapunov_spectrum(run, fixed_time(2, 50, 100));
  pde::Run unperturbed = run;
  unperturbed.problem.initial.perturbation.kind = pde::PerturbationKind::none;
  const auto system = pde::make_system(unperturbed);
  const auto u = pde::initial_state(unperturbed, system);
  const Eigen::VectorXcd eig = system.jacobian(0.0, u).eigenvalues();
  std::vector<double> re(eig.size());
  for (Eigen::Index i = 0; i < eig.size(); ++i) re[i] = eig[i].real();
  std::sort(re.rbegin(), re.rend());
  ASSERT_LT(re[0], 0.0);
  // Transient effects decay like 1/T: compare to a fraction of the spectral gap.
  EXPECT_NEAR(r.lambda[0], re[0], 0.02 * std::abs(re[0]));
  EXPECT_NEAR(r.lambda[1], re[1], 0.02 * std::abs(re[1]));
}

// σ₀ = 0.15 is inside the unstable window; on 21 points the flow settles on a limit cycle:
// one exponent is 0 (the direction along the orbit), the next one clearly negative.
TEST(LyapunovModel, LimitCycleHasOneZeroExponent) {
  const auto r = analysis::lyapunov_spectrum(paper_run(0.15, 21), fixed_time(2, 100, 300));
  ASSERT_TRUE(std::isfinite(r.lambda_err[0]) && std::isfinite(r.lambda_err[1]));
  EXPECT_LT(r.lambda_err[0], 0.02);
  EXPECT_NEAR(r.lambda[0], 0.0, 3 * r.lambda_err[0]);
  EXPECT_LT(r.lambda[1], -5 * r.lambda_err[1]);
}

// Full spectrum on a small grid: Σλ equals the time average of tr J over the same window
// (Liouville), whatever the averaging time.
TEST(LyapunovModel, FullSpectrumSumsToTheAverageTrace) {
  const auto run = paper_run(0.15, 11);
  const auto size = pde::make_system(run).size();
  const auto r = analysis::lyapunov_spectrum(run, fixed_time(size, 20, 20));
  ASSERT_EQ(static_cast<int>(r.lambda.size()), size);
  const double sum = std::accumulate(r.lambda.begin(), r.lambda.end(), 0.0);
  ASSERT_LT(r.trace_average, -10.0);
  EXPECT_NEAR(sum, r.trace_average, 1e-4 * std::abs(r.trace_average));
}

}  // namespace

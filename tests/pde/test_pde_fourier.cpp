// The periodic spectral ∂ᵧ² by FFT (pde::FourierSecondDerivative, Discretisation::fast_laplacian):
// it equals the dense circulant matrix to rounding for odd and even n; the system's J·v through
// it equals difference quotients where no dense matrix exists (above 1024 points); a GMRES run
// on it agrees with the dense run to the integration tolerance; grids without dense stencils
// refuse the dense solver naming gmres.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "pde_test_support.hpp"
#include "rheochaos/pde/fourier_second_derivative.hpp"

namespace {

using namespace pde_test;
using model::BoundaryCondition;

std::vector<double> random_values(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (auto& v : x) v = 0.2 + u(rng);
  return x;
}

TEST(FourierSecondDerivative, EqualsTheDenseMatrixToRounding) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (int n : {4, 5, 6, 7, 16, 17, 64, 99, 128, 255, 1024}) {
    for (double L : {10.0, 2.0 * 3.141592653589793}) {
      if (n == 1024 && L != 10.0) continue;  // building the dense rows dominates the test's time
      const auto grid = pde::make_discretisation(pde::Scheme::spectral, BoundaryCondition::periodic_rate, L, n);
      ASSERT_TRUE(grid->has_fast_laplacian());
      ASSERT_TRUE(grid->has_stencils());
      const auto sigma = random_values(n, 7 + static_cast<std::uint64_t>(n));
      std::vector<double> fast(sigma.size());
      grid->fast_laplacian(sigma.data(), fast.data());
      double worst = 0, scale = 0;
      for (int j = 0; j < n; ++j) {
        const pde::Stencil& row = grid->laplacian(j);
        double magnitude = 0;
        for (std::size_t k = 0; k < row.node.size(); ++k) magnitude += std::fabs(row.weight[k] * sigma[row.node[k]]);
        scale = std::max(scale, magnitude);
        worst = std::max(worst, std::fabs(fast[j] - row.apply(sigma.data(), 0.0)));
      }
      // The dense product's rounding bound: n·ε·Σ|terms| (its circulant column is itself a sum
      // of n terms of size κ_max²). Measured: ≈ 0.07 n·ε·Σ|terms|.
      EXPECT_LT(worst, n * eps * scale) << "n = " << n << ", L = " << L;
    }
  }
}

TEST(FourierSecondDerivative, DifferentiatesTrigonometricPolynomialsExactly) {
  // ∂ᵧ² cos(2πmy/L) = −(2πm/L)² cos(2πmy/L) for every resolved m, Nyquist included (even n).
  for (int n : {8, 9, 2048, 2049}) {
    const double L = 3.0;
    const pde::FourierSecondDerivative d2(n, L);
    for (int m : {0, 1, 3, n / 2}) {
      std::vector<double> x(n), out(n);
      // the phase reduced exactly (m·j mod n), so that x itself is accurate to rounding
      for (int j = 0; j < n; ++j) x[j] = std::cos(2 * M_PI * static_cast<double>((static_cast<long>(m) * j) % n) / n);
      d2.apply(x.data(), out.data());
      const double k2 = std::pow(2 * M_PI * m / L, 2), k2_max = std::pow(M_PI * n / L, 2);
      double worst = 0;
      for (int j = 0; j < n; ++j) worst = std::max(worst, std::fabs(out[j] + k2 * x[j]));
      // Rounding of the transforms is amplified by up to κ_max² (measured ≈ 5 ε κ_max²).
      EXPECT_LT(worst, 20 * std::numeric_limits<double>::epsilon() * std::log2(n) * k2_max)
          << "n = " << n << ", m = " << m;
    }
  }
  EXPECT_THROW(pde::FourierSecondDerivative(0, 1.0), std::invalid_argument);
  EXPECT_THROW(pde::FourierSecondDerivative(8, -1.0), std::invalid_argument);
}

pde::Run periodic_run(int points) {
  auto run = base_run(0.7975, 0.1773);
  run.problem.bc = BoundaryCondition::periodic_rate;
  run.problem.rate = 0.05;
  run.grid.scheme = pde::Scheme::spectral;
  run.grid.points = points;
  run.output.t_end = 1;
  run.output.interval = 0.1;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  return run;
}

TEST(FourierSecondDerivative, LargeGridsAreMatrixFree) {
  auto run = periodic_run(2048);
  run.solver.linear_solver = pde::LinearSolverKind::gmres;
  const auto system = pde::make_system(run);
  EXPECT_FALSE(system.discretisation().has_stencils());
  EXPECT_FALSE(system.has_assembled_jacobian());
  EXPECT_EQ(system.jacobian_pattern().size(), 4u * 2048u);  // only the local (s, w) entries
  std::vector<double> values(system.jacobian_pattern().size());
  const auto u = pde::initial_state(run, system);
  EXPECT_THROW(system.jacobian_values(0.0, u.data(), values.data()), std::logic_error);
  EXPECT_THROW((void)system.discretisation().laplacian(0), std::logic_error);
  // J·v (FFT) against central difference quotients of the right-hand side (FFT too).
  const int n = system.size();
  std::vector<double> v(n), up(u), um(u), fp(n), fm(n), Jv(n);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> dist(-1, 1);
  for (auto& x : v) x = dist(rng);
  const double h = 1e-6;
  for (int i = 0; i < n; ++i) {
    up[i] += h * v[i];
    um[i] -= h * v[i];
  }
  system.rhs(0.0, up.data(), fp.data());
  system.rhs(0.0, um.data(), fm.data());
  system.jacobian_vector_product(0.0, u.data(), v.data(), Jv.data());
  double worst = 0, scale = 0;
  for (int i = 0; i < n; ++i) {
    const double dq = (fp[i] - fm[i]) / (2 * h);
    worst = std::max(worst, std::fabs(Jv[i] - dq));
    scale = std::max(scale, std::fabs(dq));
  }
  EXPECT_LT(worst, 1e-6 * scale);
  // The dense Newton matrix is refused, naming the alternative; GMRES is accepted.
  for (auto kind : {pde::LinearSolverKind::dense, pde::LinearSolverKind::automatic}) {
    run.solver.linear_solver = kind;
    try {
      run.validate();
      ADD_FAILURE() << "dense accepted at 2048 points";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("use gmres"), std::string::npos) << e.what();
    }
  }
  run.solver.linear_solver = pde::LinearSolverKind::gmres;
  EXPECT_NO_THROW(run.validate());
}

TEST(FourierSecondDerivative, LargeGridRunKeepsTheImposedRate) {
  auto run = periodic_run(4096);
  run.output.t_end = 0.05;
  run.output.interval = 0.05;
  run.solver.linear_solver = pde::LinearSolverKind::gmres;
  Recorder rec;
  const auto outcome = pde::integrate(run, {&rec});
  ASSERT_EQ(outcome.status, pde::RunStatus::completed);
  ASSERT_FALSE(rec.mean_gdot.empty());
  EXPECT_NEAR(rec.mean_gdot.back(), rec.mean_gdot.front(), 1e-8);  // the perturbed start's rate
  EXPECT_EQ(outcome.stats.jac_evals, 0);
}

double largest_difference(const Recorder& a, const Recorder& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.t.size(); ++k) m = std::max(m, max_abs_diff(a.unknowns[k], b.unknowns[k]));
  return m;
}

TEST(FourierSecondDerivative, GmresRunAgreesWithTheDenseRun) {
  // Odd and even n: GMRES (FFT J·v, fd2 preconditioner) and dense LU of the assembled
  // Jacobian, each against a tight dense run, stay within 3× the dense run's own error.
  for (int points : {63, 64}) {
    auto run = periodic_run(points);
    auto tight = run;
    tight.solver.rtol = 1e-10;
    tight.solver.atol = 1e-13;
    Recorder exact, dense, gmres;
    (void)pde::integrate(tight, {&exact});
    (void)pde::integrate(run, {&dense});
    run.solver.linear_solver = pde::LinearSolverKind::gmres;
    (void)pde::integrate(run, {&gmres});
    ASSERT_EQ(gmres.t.size(), exact.t.size());
    const double dense_error = largest_difference(dense, exact);
    ASSERT_GT(dense_error, 0.0);
    EXPECT_LT(largest_difference(gmres, exact), 3 * dense_error) << points << " points";
    EXPECT_LT(dense_error, 1e-5) << points << " points";
  }
}

}  // namespace

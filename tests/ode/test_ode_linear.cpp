// A stiff linear system with an exact solution (the discrete heat equation, stiffness ratio
// ≈ 1500): every linear-solver path of both integrators reaches it, with an error that follows
// the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include <Eigen/Dense>
#include <numbers>

#include "rheochaos/ode/band_lu.hpp"
#include "rheochaos/ode/cvode.hpp"
#include "rheochaos/ode/ida.hpp"
#include "test_systems.hpp"

namespace {

using namespace ode_test;

enum class Path { dense, band, band_dq, krylov, krylov_preconditioned };
std::string name(Path p) {
  switch (p) {
    case Path::dense: return "dense";
    case Path::band: return "band";
    case Path::band_dq: return "band (difference quotients)";
    case Path::krylov: return "GMRES";
    case Path::krylov_preconditioned: return "GMRES + tridiagonal preconditioner";
  }
  return "";
}

ode::OdeProblem heat_ode(const Heat& heat, Path path) {
  ode::OdeProblem p;
  p.size = heat.n;
  p.rhs = [heat](double, ode::ConstVector y, ode::MutableVector f) { heat.apply(y.data(), f.data()); };
  const auto jac = [heat](double, ode::ConstVector, ode::ConstVector, ode::MatrixView J) { heat.fill(J, 0.0, 1.0); };
  switch (path) {
    case Path::dense: p.jacobian = ode::OdeProblem::DenseJacobian{jac}; break;
    case Path::band: p.jacobian = ode::OdeProblem::BandJacobian{1, 1, jac}; break;
    case Path::band_dq: p.jacobian = ode::OdeProblem::BandJacobian{1, 1, {}}; break;
    case Path::krylov: {
      ode::OdeProblem::MatrixFreeJacobian mf;
      mf.times_vector = [heat](double, ode::ConstVector, ode::ConstVector, ode::ConstVector v, ode::MutableVector Jv) {
        heat.apply(v.data(), Jv.data());
      };
      mf.krylov.max_dimension = 60;  // unpreconditioned GMRES on a stiff operator needs room
      p.jacobian = mf;
      break;
    }
    case Path::krylov_preconditioned: {
      ode::OdeProblem::MatrixFreeJacobian mf;  // J·v by difference quotients of f
      mf.preconditioner.solve = [heat](double, ode::ConstVector, ode::ConstVector, ode::ConstVector r,
                                       ode::MutableVector z, double gamma, double) {
        heat.solve_shifted(gamma, r.data(), z.data());
      };
      p.jacobian = mf;
      break;
    }
  }
  return p;
}

ode::DaeProblem heat_dae(const Heat& heat, Path path) {
  ode::DaeProblem p;
  p.size = heat.n;
  p.residual = [heat](double, ode::ConstVector y, ode::ConstVector yp, ode::MutableVector r) {
    heat.apply(y.data(), r.data());
    for (int j = 0; j < heat.n; ++j) r[j] = yp[j] - r[j];
  };
  const auto jac = [heat](double, double cj, ode::ConstVector, ode::ConstVector, ode::ConstVector, ode::MatrixView J) {
    heat.fill(J, cj, -1.0);
  };
  switch (path) {
    case Path::dense: p.jacobian = ode::DaeProblem::DenseJacobian{jac}; break;
    case Path::band: p.jacobian = ode::DaeProblem::BandJacobian{1, 1, jac}; break;
    case Path::band_dq: p.jacobian = ode::DaeProblem::BandJacobian{1, 1, {}}; break;
    case Path::krylov: {
      ode::DaeProblem::MatrixFreeJacobian mf;
      mf.times_vector = [heat](double, double cj, ode::ConstVector, ode::ConstVector, ode::ConstVector,
                               ode::ConstVector v, ode::MutableVector Jv) {
        heat.apply(v.data(), Jv.data());
        for (int j = 0; j < heat.n; ++j) Jv[j] = cj * v[j] - Jv[j];
      };
      mf.krylov.max_dimension = 60;
      p.jacobian = mf;
      break;
    }
    case Path::krylov_preconditioned: {
      ode::DaeProblem::MatrixFreeJacobian mf;
      // cj I − A = cj (I − A/cj)
      mf.preconditioner.solve = [heat](double, double cj, ode::ConstVector, ode::ConstVector, ode::ConstVector,
                                       ode::ConstVector v, ode::MutableVector z, double) {
        heat.solve_shifted(1.0 / cj, v.data(), z.data());
        for (double& x : z) x /= cj;
      };
      p.jacobian = mf;
      break;
    }
  }
  return p;
}

constexpr double t_end = 0.1;  // e^{λ₁ t} ≈ 0.37: the slow mode is still O(1)

template <class Integrator>
double final_error(Integrator& integrator, const Heat& heat) {
  integrator.advance(t_end);
  return max_abs_diff(integrator.state(), heat.exact(t_end));
}

ode::IntegratorSettings settings_for(double rtol) {
  ode::IntegratorSettings s;
  s.rtol = rtol;
  s.atol = rtol * 1e-3;  // the relative tolerance governs
  s.max_steps = 100000;
  return s;
}

// Error at t_end for rtol = 1e-4, 1e-6, 1e-8 with both integrators on every linear-solver path:
// it stays below a small multiple of rtol, and falls by about the tolerance ratio (log-log slope
// 1 within ±0.3).
TEST(StiffLinear, ErrorFollowsTheToleranceOnEveryPath) {
  const Heat heat;
  for (Path path : {Path::dense, Path::band, Path::band_dq, Path::krylov, Path::krylov_preconditioned}) {
    for (bool use_ida : {false, true}) {
      std::vector<double> errors;
      const std::vector<double> tolerances{1e-4, 1e-6, 1e-8};
      for (double rtol : tolerances) {
        double error = 0;
        if (use_ida) {
          ode::Ida ida(heat_dae(heat, path), settings_for(rtol), 0.0, heat.exact(0.0));
          error = final_error(ida, heat);
        } else {
          ode::Cvode cvode(heat_ode(heat, path), settings_for(rtol), 0.0, heat.exact(0.0));
          error = final_error(cvode, heat);
        }
        errors.push_back(error);
        EXPECT_LT(error, 20 * rtol) << name(path) << (use_ida ? " IDA" : " CVODE") << " rtol " << rtol;
      }
      const double slope = std::log(errors.front() / errors.back()) / std::log(tolerances.front() / tolerances.back());
      EXPECT_NEAR(slope, 1.0, 0.3) << name(path) << (use_ida ? " IDA" : " CVODE") << ": errors " << errors[0] << ", "
                                   << errors[1] << ", " << errors[2];
    }
  }
}

TEST(StiffLinear, KrylovStatisticsShowThePreconditioner) {
  const Heat heat;
  ode::Cvode plain(heat_ode(heat, Path::krylov), settings_for(1e-6), 0.0, heat.exact(0.0));
  ode::Cvode preconditioned(heat_ode(heat, Path::krylov_preconditioned), settings_for(1e-6), 0.0, heat.exact(0.0));
  plain.advance(t_end);
  preconditioned.advance(t_end);
  const ode::Statistics a = plain.statistics(), b = preconditioned.statistics();
  EXPECT_GT(a.linear_iterations, 0);
  EXPECT_GT(a.jacobian_times_evals, 0);
  EXPECT_EQ(a.preconditioner_solves, 0);
  EXPECT_GT(b.preconditioner_solves, 0);
  // An exact preconditioner leaves GMRES about one iteration per Newton iteration.
  EXPECT_LE(b.linear_iterations, 2 * b.nonlinear_iterations);
  EXPECT_LT(b.linear_iterations, a.linear_iterations) << a.linear_iterations << " " << a.nonlinear_iterations << " "
                                                    << b.linear_iterations << " " << b.nonlinear_iterations;
  EXPECT_EQ(a.jacobian_evals, 0);
}

TEST(StiffLinear, DirectSolversNeedFewSteps) {
  // Stiffness is what BDF is for: the step count is set by the slow mode, not by λ_n·t ≈ −500.
  const Heat heat;
  ode::Cvode cvode(heat_ode(heat, Path::band), settings_for(1e-6), 0.0, heat.exact(0.0));
  cvode.advance(t_end);
  EXPECT_LT(cvode.statistics().steps, 300);
}

}  // namespace

namespace {

// The periodic second-difference matrix: tridiagonal plus the two corners.
std::vector<std::pair<int, int>> periodic_pattern(int n) {
  std::vector<std::pair<int, int>> p;
  for (int i = 0; i < n; ++i)
    for (int d : {-1, 0, 1}) p.emplace_back(i, (i + d + n) % n);
  return p;
}

TEST(BandOrdering, CuthillMcKeeFoldsAPeriodicRing) {
  const int n = 100;
  const auto pattern = periodic_pattern(n);
  const ode::BandOrdering ordering = ode::reduce_bandwidth(n, pattern);
  ASSERT_EQ(ordering.position.size(), static_cast<std::size_t>(n));
  EXPECT_LE(ordering.lower, 2);  // natural order: n − 1
  EXPECT_LE(ordering.upper, 2);
  // A pattern that is already narrow keeps its order.
  std::vector<std::pair<int, int>> tridiagonal;
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - 1); j <= std::min(n - 1, i + 1); ++j) tridiagonal.emplace_back(i, j);
  const ode::BandOrdering kept = ode::reduce_bandwidth(n, tridiagonal);
  EXPECT_TRUE(kept.position.empty());
  EXPECT_EQ(kept.lower, 1);
  EXPECT_EQ(kept.upper, 1);
  EXPECT_THROW((void)ode::reduce_bandwidth(n, std::vector<std::pair<int, int>>{{0, n}}), std::invalid_argument);
}

TEST(BandOrdering, BandLuSolvesThePeriodicSystemInTheCallersNumbering) {
  const int n = 64;
  const auto pattern = periodic_pattern(n);
  ode::BandLu lu(n, ode::reduce_bandwidth(n, pattern));
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  lu.set_zero();
  ode::MatrixView M = lu.matrix();
  for (auto [i, j] : pattern) {
    const double v = i == j ? 3.0 + 0.01 * i : -1.0 - 0.001 * j;  // I − γA-like, not symmetric
    M(i, j) += v;
    dense(i, j) += v;
  }
  ASSERT_TRUE(lu.factor());
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  Eigen::VectorXd x = b;
  lu.solve(ode::MutableVector(x.data(), static_cast<std::size_t>(n)));
  EXPECT_LT((dense * x - b).norm(), 1e-12 * b.norm());
}

// The periodic heat equation u̇ = A u through CVODE's band solver in Cuthill–McKee order:
// the same solution as the dense solver.
TEST(BandOrdering, CvodeWithAReorderedBandJacobian) {
  const int n = 80;
  const double c = n * n;  // 1/h² on a ring of length 1
  const auto apply = [n, c](const double* u, double* f) {
    for (int j = 0; j < n; ++j) f[j] = c * (u[(j + n - 1) % n] - 2 * u[j] + u[(j + 1) % n]);
  };
  const auto fill = [n, c](ode::MatrixView J) {
    for (int j = 0; j < n; ++j) {
      J(j, j) += -2 * c;
      J(j, (j + n - 1) % n) += c;
      J(j, (j + 1) % n) += c;
    }
  };
  ode::OdeProblem p;
  p.size = n;
  p.rhs = [apply](double, ode::ConstVector y, ode::MutableVector f) { apply(y.data(), f.data()); };
  const ode::BandOrdering ordering = ode::reduce_bandwidth(n, periodic_pattern(n));
  p.jacobian = ode::OdeProblem::BandJacobian{
      ordering.lower, ordering.upper, [fill](double, ode::ConstVector, ode::ConstVector, ode::MatrixView J) { fill(J); },
      ordering.position};
  ode::OdeProblem dense = p;
  dense.jacobian = ode::OdeProblem::DenseJacobian{
      [fill](double, ode::ConstVector, ode::ConstVector, ode::MatrixView J) { fill(J); }};
  std::vector<double> u0(n);
  for (int j = 0; j < n; ++j) u0[j] = std::cos(2 * std::numbers::pi * j / n) + 0.3 * std::sin(6 * std::numbers::pi * j / n);
  ode::IntegratorSettings s;
  s.rtol = 1e-8;
  s.atol = 1e-10;
  s.max_steps = 100000;
  ode::Cvode banded(p, s, 0.0, u0), reference(dense, s, 0.0, u0);
  banded.advance(0.01);
  reference.advance(0.01);
  EXPECT_LT(max_abs_diff(banded.state(), reference.state()), 1e-9);
  // The cosine mode decays as e^{λt}, λ = −4c sin²(π/n).
  const double lambda = -4 * c * std::pow(std::sin(std::numbers::pi / n), 2);
  EXPECT_NEAR(banded.state()[0], std::exp(lambda * 0.01), 1e-6);  // the sine mode vanishes at node 0
  // The same ordering with SUNDIALS' band solver is refused.
  s.kernels = ode::Kernels::sundials;
  EXPECT_THROW(ode::Cvode(p, s, 0.0, u0), std::invalid_argument);
}

// Two copies of the heat equation and a clock, y = [u, v, q] with u̇ = Au, v̇ = Av, q̇ = 1: a band
// Jacobian with block size n (the tangent equations' shape) gives CVODE the Newton matrix
// diag(I − γA, I − γA, 1). Both copies reach the exact solution, as cheaply as one copy alone —
// with the identity in the v block, as a one-block solver would leave it, the stiff copy would
// need orders of magnitude more steps.
TEST(StiffLinear, BlockDiagonalBandNewtonMatrixServesEveryCopy) {
  const Heat heat;
  const int n = heat.n;
  ode::OdeProblem p;
  p.size = 2 * n + 1;
  p.rhs = [heat, n](double, ode::ConstVector y, ode::MutableVector f) {
    heat.apply(y.data(), f.data());
    heat.apply(y.data() + n, f.data() + n);
    f[2 * n] = 1.0;
  };
  ode::OdeProblem::BandJacobian band(
      1, 1, [heat](double, ode::ConstVector, ode::ConstVector, ode::MatrixView J) { heat.fill(J, 0.0, 1.0); });
  band.block_size = n;
  p.jacobian = band;
  std::vector<double> y0 = heat.exact(0.0), start(2 * n + 1, 0.0);
  std::copy(y0.begin(), y0.end(), start.begin());
  std::copy(y0.begin(), y0.end(), start.begin() + n);
  start[2 * n] = 0.25;
  ode::Cvode both(p, settings_for(1e-6), 0.0, start);
  both.advance(t_end);
  const std::vector<double> y = both.state(), exact = heat.exact(t_end);
  const std::vector<double> u(y.begin(), y.begin() + n), v(y.begin() + n, y.begin() + 2 * n);
  EXPECT_LT(max_abs_diff(u, exact), 20e-6);
  EXPECT_LT(max_abs_diff(v, exact), 20e-6);
  EXPECT_NEAR(y[2 * n], 0.25 + t_end, 1e-12);
  ode::Cvode one(heat_ode(heat, Path::band), settings_for(1e-6), 0.0, heat.exact(0.0));
  one.advance(t_end);
  EXPECT_LE(both.statistics().steps, one.statistics().steps + 5)
      << both.statistics().steps << " vs " << one.statistics().steps;

  // Bad shapes are refused naming the value.
  band.block_size = 2 * n + 2;
  p.jacobian = band;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  band.block_size = n;
  band.jacobian = {};
  p.jacobian = band;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace

// Convergence: observed spatial order ≈ 2 (fd2), ≈ 4 (fd4), exponential (spectral) for every
// boundary condition on a smooth nonlinear relaxation; temporal error tracking the tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "pde_test_support.hpp"

using namespace rheochaos;
using model::BoundaryCondition;
using pde_test::base_run;
using pde_test::Recorder;

namespace {

// Compare at y = jL/8 (bounded) or jL/4 (periodic): nodes of every uniform grid used here.
int sample_count(BoundaryCondition bc) { return bc == BoundaryCondition::periodic_rate ? 4 : 8; }

pde::Run problem(BoundaryCondition bc, pde::Scheme scheme, int intervals) {
  auto run = base_run(0.7975, 0.03);
  run.problem.bc = bc;
  run.problem.rate = 0.05;
  run.grid.length = 4;
  run.problem.plate_mass = 0.5;
  run.grid.scheme = scheme;
  run.grid.points = bc == BoundaryCondition::periodic_rate ? intervals : intervals + 1;
  run.output.t_end = 1;
  run.output.interval = 1;
  run.solver.rtol = 1e-12;
  run.solver.atol = 1e-15;
  const auto grid = pde::make_discretisation(scheme, bc, run.grid.length, intervals, run.problem.plate_mass);
  const model::FlowCurve fc = run.problem.model.flow_curve(run.problem.phi);
  run.problem.initial.state = pde::InitialState::profile;
  // σ = σ₀, w = bσ₀ + B sin²(πy/L): smooth, compatible with every boundary condition.
  for (double y : grid->nodes()) {
    const double s = std::sin(std::numbers::pi * y / run.grid.length);
    run.problem.initial.sigma.push_back(run.problem.drive.value);
    run.problem.initial.w.push_back(fc.b * run.problem.drive.value + 0.015 * s * s);
  }
  return run;
}

// Final σ at y = jL/8 (j = 0 … 8, periodic 0 … 7).
std::vector<double> final_samples(const pde::Run& run) {
  Recorder rec;
  (void)pde::integrate(run, {&rec});
  const auto sys = pde::make_system(run);
  const auto& y = sys.discretisation().nodes();
  const auto& f = rec.sigma.back();
  const bool periodic = run.problem.bc == BoundaryCondition::periodic_rate;
  const int samples = sample_count(run.problem.bc);
  const int count = periodic ? samples : samples + 1;
  std::vector<double> out;
  const int n = static_cast<int>(y.size()) - 1;
  for (int k = 0; k < count; ++k) {
    const double x = k * run.grid.length / samples;
    if (run.grid.scheme != pde::Scheme::spectral || periodic) {
      const int j = static_cast<int>(std::lround(x / run.grid.length * (periodic ? n + 1 : n)));
      out.push_back(f[j]);
      continue;
    }
    // Chebyshev–Lobatto barycentric interpolation (weights (−1)^j, halved at the ends).
    double num = 0, den = 0;
    bool at_node = false;
    for (int j = 0; j <= n; ++j) {
      const double d = x - y[j];
      if (std::fabs(d) < 1e-14) {
        out.push_back(f[j]);
        at_node = true;
        break;
      }
      const double w = ((j % 2) ? -1.0 : 1.0) * ((j == 0 || j == n) ? 0.5 : 1.0) / d;
      num += w * f[j];
      den += w;
    }
    if (!at_node) out.push_back(num / den);
  }
  return out;
}

double error(const std::vector<double>& a, const std::vector<double>& ref) {
  return pde_test::max_abs_diff(a, ref);
}

class SpatialConvergence : public ::testing::TestWithParam<BoundaryCondition> {};

TEST_P(SpatialConvergence, ObservedOrders) {
  const BoundaryCondition bc = GetParam();
  const auto reference = final_samples(problem(bc, pde::Scheme::spectral, 48));
  const auto evolved = final_samples(problem(bc, pde::Scheme::spectral, 12));
  std::vector<double> initial(reference.size(), 0.03);
  ASSERT_GT(error(reference, initial), 1e-4) << "the solution must evolve";
  const std::string name(model::to_string(bc));

  std::vector<double> e2, e4, es;
  for (int n : {16, 32, 64, 128}) e2.push_back(error(final_samples(problem(bc, pde::Scheme::fd2, n)), reference));
  for (int n : {32, 64, 128, 256}) e4.push_back(error(final_samples(problem(bc, pde::Scheme::fd4, n)), reference));
  const bool periodic = bc == BoundaryCondition::periodic_rate;
  const std::vector<int> spectral_n = periodic ? std::vector<int>{4, 8, 12, 16} : std::vector<int>{6, 12, 18, 24};
  for (int n : spectral_n) es.push_back(error(final_samples(problem(bc, pde::Scheme::spectral, n)), reference));
  for (std::size_t i = 0; i + 1 < e2.size(); ++i) {
    const double order = std::log2(e2[i] / e2[i + 1]);
    std::printf("%s fd2 n=%d error %.3e order %.3f\n", name.c_str(), 16 << i, e2[i + 1], order);
    EXPECT_NEAR(order, 2.0, 0.2) << name << " fd2 refinement " << i;
  }
  for (std::size_t i = 0; i + 1 < e4.size(); ++i) {
    const double order = std::log2(e4[i] / e4[i + 1]);
    std::printf("%s fd4 n=%d error %.3e order %.3f\n", name.c_str(), 32 << i, e4[i + 1], order);
    // Walls and periodic: 4.0-4.2. With a derivative condition (top, plate) the one-sided
    // boundary stencil adds an h^5 term that dominates on coarse grids: the observed order
    // falls from 4.8 towards 4 (4.8, 4.7, 4.5 on n = 32…256). A second- or third-order boundary
    // closure would show <= 3.
    EXPECT_GT(order, 3.6) << name << " fd4 refinement " << i;
    EXPECT_LT(order, 5.0) << name << " fd4 refinement " << i;
  }
  // Exponential: equal steps in n divide the error by a factor that does not shrink (an
  // algebraic order p would give factors (n₂/n₁)^p → 1), down to below 1e-9.
  for (std::size_t i = 0; i < es.size(); ++i)
    std::printf("%s spectral n=%d error %.3e\n", name.c_str(), spectral_n[i], es[i]);
  for (std::size_t i = 0; i + 1 < es.size(); ++i) {
    if (es[i + 1] < 1e-11) break;  // at the reference's/time integration's floor
    EXPECT_GT(es[i] / es[i + 1], 8.0) << name << " spectral step " << i;
  }
  EXPECT_LT(es.back(), 1e-9) << name;
  // Spectral with 25 (periodic 16) points beats fd4 with 65.
  EXPECT_LT(es.back(), e4[1]) << name;
  (void)evolved;
}

INSTANTIATE_TEST_SUITE_P(AllBoundaryConditions, SpatialConvergence,
                         ::testing::Values(BoundaryCondition::stress_both_walls, BoundaryCondition::stress_top,
                                           BoundaryCondition::massive_plate, BoundaryCondition::periodic_rate),
                         [](const auto& param_info) { return std::string(model::to_string(param_info.param)); });

TEST(TemporalConvergence, ErrorTracksTheTolerance) {
  // Nonlinear unstable flow (σ₀ = 0.17) with a random perturbation, fd2, 81 points, t = 3.
  auto run = base_run(0.7975, 0.17);
  run.grid.points = 81;
  run.output.t_end = 3;
  run.output.interval = 3;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-2, 7, 1, {}};
  auto solve = [&](double rtol) {
    run.solver.rtol = rtol;
    run.solver.atol = rtol * 1e-3;
    Recorder rec;
    (void)pde::integrate(run, {&rec});
    return rec.sigma.back();
  };
  const auto reference = solve(1e-12);
  double previous = 0;
  for (double rtol : {1e-4, 1e-6, 1e-8}) {
    const double e = pde_test::max_abs_diff(solve(rtol), reference);
    std::printf("rtol %.0e: max error in sigma %.3e\n", rtol, e);
    EXPECT_LT(e, 300 * rtol);  // global error within a modest multiple of the tolerance
    if (previous > 0) {
      EXPECT_LT(e, previous / 10) << "100x tighter tolerance gives < 10x smaller error";
    }
    previous = e;
  }
}

}  // namespace

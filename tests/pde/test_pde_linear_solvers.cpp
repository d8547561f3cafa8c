// The Newton linear solvers of the PDE integration (SolverSettings::linear_solver): band, dense
// and preconditioned GMRES reach the same solution within the integration error, periodic grids
// are solved as bands after reordering, and impossible combinations are refused up front.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "pde_test_support.hpp"

namespace {

using namespace pde_test;

pde::Run unstable_case(pde::Scheme scheme = pde::Scheme::fd2) {
  auto run = base_run(0.7975, 0.1773);
  run.grid.points = 81;
  run.grid.scheme = scheme;
  run.output.t_end = 2;
  run.output.interval = 0.1;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  return run;
}

double largest_difference(const Recorder& a, const Recorder& b) {
  double m = 0;
  for (std::size_t k = 0; k < a.t.size(); ++k) m = std::max(m, max_abs_diff(a.unknowns[k], b.unknowns[k]));
  return m;
}

// Each solver's error against a tight band run stays within 3× the default band run's.
void expect_solvers_agree(pde::Run run, std::initializer_list<pde::LinearSolverKind> kinds) {
  auto tight = run;
  tight.solver.rtol = 1e-10;
  tight.solver.atol = 1e-13;
  Recorder exact, reference;
  (void)pde::integrate(tight, {&exact});
  (void)pde::integrate(run, {&reference});
  const double reference_error = largest_difference(reference, exact);
  ASSERT_GT(reference_error, 0.0);
  for (auto kind : kinds) {
    auto r = run;
    r.solver.linear_solver = kind;
    Recorder rec;
    const auto summary = pde::integrate(r, {&rec});
    ASSERT_EQ(rec.t.size(), exact.t.size());
    EXPECT_LT(largest_difference(rec, exact), 3 * reference_error)
        << pde::to_string(kind) << " with " << pde::to_string(r.solver.integrator) << ", scheme "
        << pde::to_string(r.grid.scheme);
    if (kind == pde::LinearSolverKind::gmres) {
      EXPECT_EQ(summary.stats.jac_evals, 0);
    }
  }
}

TEST(LinearSolvers, BandDenseAndGmresAgreeOnFiniteDifferences) {
  for (auto integrator : {pde::IntegratorKind::cvode, pde::IntegratorKind::ida}) {
    for (auto scheme : {pde::Scheme::fd2, pde::Scheme::fd4}) {
      auto run = unstable_case(scheme);
      run.solver.integrator = integrator;
      expect_solvers_agree(run, {pde::LinearSolverKind::dense, pde::LinearSolverKind::gmres});
    }
  }
}

TEST(LinearSolvers, PeriodicGridsAsReorderedBands) {
  // Rate control, fd2 and fd4: the wrap-around coupling makes the natural band full; the
  // reordered band (optimised kernels) gives the dense solver's solution.
  for (auto scheme : {pde::Scheme::fd2, pde::Scheme::fd4}) {
    auto run = unstable_case(scheme);
    run.problem.bc = model::BoundaryCondition::periodic_rate;
    run.problem.rate = 0.05;
    expect_solvers_agree(run, {pde::LinearSolverKind::dense, pde::LinearSolverKind::gmres});
  }
}

TEST(LinearSolvers, PeriodicSpectralWithGmres) {
  auto run = unstable_case(pde::Scheme::spectral);
  run.problem.bc = model::BoundaryCondition::periodic_rate;
  run.problem.rate = 0.05;
  run.grid.points = 64;
  expect_solvers_agree(run, {pde::LinearSolverKind::gmres});
}

void expect_rejected(pde::Run run, const std::string& fragment) {
  try {
    run.validate();
    FAIL() << "accepted: " << fragment;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(LinearSolvers, ImpossibleCombinationsNameTheOptionAndAnAlternative) {
  auto spectral = unstable_case(pde::Scheme::spectral);
  spectral.solver.linear_solver = pde::LinearSolverKind::band;
  expect_rejected(spectral, "linear solver = band");
  expect_rejected(spectral, "use dense or gmres");
  spectral.solver.linear_solver = pde::LinearSolverKind::gmres;
  expect_rejected(spectral, "use dense");
  auto large = unstable_case();
  large.grid.points = 3000;  // 5 998 unknowns
  large.solver.linear_solver = pde::LinearSolverKind::dense;
  expect_rejected(large, "linear solver = dense");
  expect_rejected(large, "use band or gmres");
  auto krylov = unstable_case();
  krylov.solver.linear_solver = pde::LinearSolverKind::gmres;
  krylov.solver.krylov_dimension = 0;
  expect_rejected(krylov, "krylov dimension");
  EXPECT_EQ(pde::parse_linear_solver("gmres"), pde::LinearSolverKind::gmres);
  EXPECT_EQ(pde::to_string(pde::parse_linear_solver("auto")), "auto");
  EXPECT_THROW((void)pde::parse_linear_solver("lu"), std::invalid_argument);
}

}  // namespace

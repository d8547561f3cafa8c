// Implicit integration of the σ–w PDE on the paper's unstable case (φ = 0.7975, Γ = 1e-3,
// walls, fd2, CVODE BDF with the banded analytic Jacobian, rtol 1e-6, atol 1e-9, seed 1,
// output interval 1, |γ̇|/Γ relaxation):
//   BM_PdeL10       σ₀ = 0.17,   L = 10, 200 points, t = 300 (notes/pde-benchmark.md, 2026-12-13)
//   BM_PdeL10Paper  σ₀ = 0.1773, L = 10, 200 points, t = 300 (issue 8's case), per kernel layer
//                   (0: optimised, 1: SUNDIALS' own) and integrator (0: CVODE, 1: IDA)
//   BM_PdeL60       σ₀ = 0.17,   L = 60, 400 points, t = 400
//   BM_PdeStepCost  cost per step against the grid size (t = 1 from the perturbed stationary
//                   state; counter us_per_step) for fd2, fd4 (walls, band) and the periodic
//                   spectral scheme (rate control, GMRES on the FFT J·v preconditioned by fd2,
//                   to 4096 points; bench_pde_cost.cpp gives the same per step in instructions)
// Counters: steps, RHS and Jacobian evaluations, mean and std of ⟨γ̇⟩ over the second half.
// Compare with python/reference/scipy_mol.py (notes/pde-benchmark.md).
#include <benchmark/benchmark.h>

#include "rheochaos/pde/integrator.hpp"

namespace {

using namespace rheochaos;

pde::Run paper_run(double sigma0, double length, int points, double t_end) {
  pde::Run run;
  run.problem.phi = 0.7975;
  run.problem.model.Gamma = 1e-3;
  run.problem.model.relaxation_rate = model::RelaxationRate::absolute;  // as measured in notes/pde-benchmark.md
  run.problem.drive = base::Drive::constant(sigma0);
  run.grid.length = length;
  run.grid.points = points;
  run.output.t_end = t_end;
  run.output.interval = 1.0;
  run.grid.scheme = pde::Scheme::fd2;
  run.solver.rtol = 1e-6;
  run.solver.atol = 1e-9;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  return run;
}

void report(benchmark::State& state, const pde::RunOutcome& summary) {
  state.counters["steps"] = static_cast<double>(summary.stats.steps);
  state.counters["rhs_evals"] = static_cast<double>(summary.stats.rhs_evals);
  state.counters["jac_evals"] = static_cast<double>(summary.stats.jac_evals);
  state.counters["mean_gdot"] = summary.statistics.mean_gdot;
  state.counters["std_gdot"] = summary.statistics.std_gdot;
  // Seconds per step (the benchmark's time is per iteration, one run each).
  state.counters["us_per_step"] =
      benchmark::Counter(static_cast<double>(summary.stats.steps) * 1e-6, benchmark::Counter::kIsIterationInvariantRate |
                                                                        benchmark::Counter::kInvert);
}

void run_case(benchmark::State& state, pde::Run run) {
  pde::RunOutcome summary;
  for (auto _ : state) {
    summary = pde::integrate(run);
    benchmark::DoNotOptimize(summary);  // the struct: benchmark 1.7.1 may move a lone double through a GPR ("+m,r") and corrupt it
  }
  report(state, summary);
}

void BM_PdeL10(benchmark::State& s) { run_case(s, paper_run(0.17, 10, 200, 300)); }
void BM_PdeL60(benchmark::State& s) { run_case(s, paper_run(0.17, 60, 400, 400)); }
void BM_PdeL10Ida(benchmark::State& s) {
  auto run = paper_run(0.17, 10, 200, 300);
  run.solver.integrator = pde::IntegratorKind::ida;
  run_case(s, run);
}

void BM_PdeL10Paper(benchmark::State& s) {
  auto run = paper_run(0.1773, 10, 200, 300);
  run.solver.kernels = s.range(0) == 0 ? ode::Kernels::optimised : ode::Kernels::sundials;
  run.solver.integrator = s.range(1) == 0 ? pde::IntegratorKind::cvode : pde::IntegratorKind::ida;
  s.SetLabel(std::string(ode::to_string(run.solver.kernels)) + " " + std::string(pde::to_string(run.solver.integrator)));
  run_case(s, run);
}

void BM_PdeStepCost(benchmark::State& s) {
  const auto scheme = static_cast<pde::Scheme>(s.range(0));
  auto run = paper_run(0.1773, 10, static_cast<int>(s.range(1)), 1.0);
  run.grid.scheme = scheme;
  run.solver.kernels = s.range(2) == 0 ? ode::Kernels::optimised : ode::Kernels::sundials;
  if (scheme == pde::Scheme::spectral) {
    run.problem.bc = model::BoundaryCondition::periodic_rate;
    run.problem.rate = 0.05;
    run.solver.linear_solver = pde::LinearSolverKind::gmres;
  }
  s.SetLabel(std::string(pde::to_string(scheme)) + " " + std::string(ode::to_string(run.solver.kernels)));
  run_case(s, run);
}

void step_cost_arguments(benchmark::internal::Benchmark* b) {
  for (int kernels : {0, 1}) {
    for (int points : {100, 200, 400, 800, 1600, 3200, 6400, 10000}) {
      if (kernels == 1 && points > 1600) continue;  // the reference layer: enough to see the ratio
      b->Args({static_cast<int>(pde::Scheme::fd2), points, kernels});
      b->Args({static_cast<int>(pde::Scheme::fd4), points, kernels});
    }
    for (int points : {64, 128, 256, 512, 1024, 2048, 4096}) {
      if (kernels == 1 && points > 1024) continue;
      b->Args({static_cast<int>(pde::Scheme::spectral), points, kernels});
    }
  }
}

}  // namespace

BENCHMARK(BM_PdeL10)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PdeL10Paper)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);  // median of 5 runs
BENCHMARK(BM_PdeL60)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PdeL10Ida)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PdeStepCost)->Apply(step_cost_arguments)->Unit(benchmark::kMillisecond)->Iterations(1);

// Implicit integration of the σ–w PDE on the paper's unstable case (φ = 0.7975, Γ = 1e-3,
// σ₀ = 0.17 mid-window, walls, fd2, CVODE BDF with the banded analytic Jacobian, rtol 1e-6):
//   L = 10, 200 points, t = 300;  L = 60, 400 points, t = 400.
// Counters: steps, RHS and Jacobian evaluations, mean and std of ⟨γ̇⟩ over the second half.
// Compare with python/reference/scipy_mol.py (notes/pde-benchmark.md).
#include <benchmark/benchmark.h>

#include "rheochaos/pde/integrator.hpp"

namespace {

using namespace rheochaos;

void run_case(benchmark::State& state, double length, int points, double t_end,
              pde::IntegratorKind integrator) {
  pde::RunSettings run;
  run.phi = 0.7975;
  run.model.Gamma = 1e-3;
  run.model.relaxation_rate = model::RelaxationRate::absolute;  // as measured in notes/pde-benchmark.md
  run.sigma0 = 0.17;
  run.length = length;
  run.points = points;
  run.t_end = t_end;
  run.output_interval = 1.0;
  run.solver.rtol = 1e-6;
  run.solver.atol = 1e-9;
  run.solver.integrator = integrator;
  run.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  pde::RunSummary summary;
  for (auto _ : state) {
    summary = pde::integrate(run);
    benchmark::DoNotOptimize(summary.mean_gdot);
  }
  state.counters["steps"] = static_cast<double>(summary.steps);
  state.counters["rhs_evals"] = static_cast<double>(summary.rhs_evals);
  state.counters["jac_evals"] = static_cast<double>(summary.jac_evals);
  state.counters["mean_gdot"] = summary.mean_gdot;
  state.counters["std_gdot"] = summary.std_gdot;
}

void BM_PdeL10(benchmark::State& s) { run_case(s, 10, 200, 300, pde::IntegratorKind::cvode); }
void BM_PdeL60(benchmark::State& s) { run_case(s, 60, 400, 400, pde::IntegratorKind::cvode); }
void BM_PdeL10Ida(benchmark::State& s) { run_case(s, 10, 200, 300, pde::IntegratorKind::ida); }

}  // namespace

BENCHMARK(BM_PdeL10)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PdeL60)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_PdeL10Ida)->Unit(benchmark::kMillisecond)->Iterations(1);

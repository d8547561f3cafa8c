// λ₁ of the σ–w model to the targets (issue 9, "Performance"): 256 grid points,
// φ = 0.7975, Γ = 1e-3, walls, fd2, rtol 1e-6, atol 1e-9, random perturbation 1e-3 (seed 1),
// |γ̇|/Γ relaxation, transient 200, one tangent vector, QR interval chosen in the transient:
//   BM_LyapunovChaotic    L = 40, σ₀ = 0.15: λ₁ > 0, run until its error ≤ 5 % of λ₁
//   BM_LyapunovLimitCycle L = 10, σ₀ = 0.15: λ₁ ≈ 0, run until its error ≤ 0.005 (absolute)
// Target: each under a minute on one core. Counters: lambda, lambda_err, t_average, steps,
// us_per_step. Also the validation systems (Lorenz, full spectrum; Lorenz-96 N = 40, λ₁).
#include <benchmark/benchmark.h>

#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/test_systems.hpp"

namespace {

using namespace rheochaos;

pde::Run paper_run(double sigma0, double length, int points) {
  pde::Run run;
  run.problem.phi = 0.7975;
  run.problem.model.Gamma = 1e-3;
  run.problem.model.relaxation_rate = model::RelaxationRate::absolute;
  run.problem.drive = base::Drive::constant(sigma0);
  run.grid.length = length;
  run.grid.points = points;
  run.grid.scheme = pde::Scheme::fd2;
  run.solver.rtol = 1e-6;
  run.solver.atol = 1e-9;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  return run;
}

void report(benchmark::State& state, const analysis::LyapunovResult& r) {
  state.counters["lambda"] = r.lambda.front();
  state.counters["lambda_err"] = r.lambda_err.front();
  state.counters["t_average"] = r.t_average;
  state.counters["converged"] = r.converged ? 1 : 0;
  state.counters["steps"] = static_cast<double>(r.statistics.steps);
  state.counters["us_per_step"] = benchmark::Counter(static_cast<double>(r.statistics.steps) * 1e-6,
                                                     benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

void model_case(benchmark::State& state, const pde::Run& run, double relative, double absolute) {
  analysis::LyapunovSettings s;
  s.transient = 200;
  s.max_time = 20000;
  s.relative_tolerance = relative;
  s.absolute_tolerance = absolute;
  analysis::LyapunovResult r;
  for (auto _ : state) {
    r = analysis::lyapunov_spectrum(run, s);
    benchmark::DoNotOptimize(r.lambda);
  }
  report(state, r);
}

void BM_LyapunovChaotic(benchmark::State& s) { model_case(s, paper_run(0.15, 40, 256), 0.05, 0.0); }
void BM_LyapunovLimitCycle(benchmark::State& s) { model_case(s, paper_run(0.15, 10, 256), 0.0, 0.005); }

void BM_LyapunovLorenzSpectrum(benchmark::State& state) {
  const auto lorenz = analysis::lorenz();
  analysis::LyapunovSettings s;
  s.exponents = 3;
  s.transient = 50;
  s.max_time = 1000;
  s.relative_tolerance = s.absolute_tolerance = 0;
  analysis::LyapunovResult r;
  for (auto _ : state) r = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, s);
  report(state, r);
}

void BM_LyapunovLorenz96(benchmark::State& state) {
  const auto l96 = analysis::lorenz96(40, 8.0);
  analysis::LyapunovSettings s;
  s.transient = 20;
  s.max_time = 200;
  s.relative_tolerance = s.absolute_tolerance = 0;
  analysis::LyapunovResult r;
  for (auto _ : state) r = analysis::lyapunov_spectrum(l96.system, 0.0, l96.initial_state, s);
  report(state, r);
}

}  // namespace

BENCHMARK(BM_LyapunovChaotic)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LyapunovLimitCycle)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LyapunovLorenzSpectrum)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_LyapunovLorenz96)->Unit(benchmark::kSecond)->Iterations(1);

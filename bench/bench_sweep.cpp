// A small (φ, σ₀) sweep on 1 and 2 worker threads (issue 9, "Performance": near-linear speed-up
// from 1 to 2 workers). 4 × 4 points, φ ∈ [0.79, 0.7975], σ₀ log-spaced over [0.05, 0.3] (flow
// everywhere: stationary below φ_c, periodic in the unstable window), L = 10, Γ = 1e-3, walls,
// fd2, 32 grid points, transient 50, averaging 100–200: a scaled-down version of the issue's
// 32 × 32 sweep (128 points, t = 2000), whose numbers are in notes/sweep.md. (Jammed starts are
// left out: with the default relaxation their tangent integration is orders of magnitude slower,
// and one such task decides the wall time whatever the scheduling; notes/sweep.md.)
// Counters: tasks, tasks_per_s, and per class the rows.
#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "rheochaos/sweep/scheduler.hpp"

namespace {

using namespace rheochaos;

sweep::Settings small_sweep() {
  sweep::Settings s;
  s.base.problem.model.Gamma = 1e-3;
  s.base.grid.length = 10;
  s.base.grid.scheme = pde::Scheme::fd2;
  s.base.grid.points = 32;
  s.grid.x = sweep::parse_axis("phi:0.79:0.7975:4");
  s.grid.y = sweep::parse_axis("sigma:0.05:0.3:4:log");
  s.classification.lyapunov.transient = 50;
  s.classification.lyapunov.min_time = 100;
  s.classification.lyapunov.max_time = 200;
  return s;
}

struct CountingSink final : sweep::RowSink {
  std::size_t rows = 0, chaotic = 0, periodic = 0;
  void row_done(const sweep::Row& row) override {
    ++rows;
    chaotic += row.kind == "chaotic";
    periodic += row.kind == "periodic";
  }
};

void BM_SmallSweep(benchmark::State& state) {
  const auto settings = small_sweep();
  std::vector<std::size_t> tasks(settings.grid.tasks());
  std::iota(tasks.begin(), tasks.end(), std::size_t{0});
  CountingSink sink;
  for (auto _ : state) {
    sink = {};
    const auto result = sweep::run_tasks(settings, tasks, sink, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(result.done);
  }
  state.counters["tasks"] = static_cast<double>(tasks.size());
  state.counters["tasks_per_s"] = benchmark::Counter(static_cast<double>(tasks.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["chaotic"] = static_cast<double>(sink.chaotic);
  state.counters["periodic"] = static_cast<double>(sink.periodic);
}
BENCHMARK(BM_SmallSweep)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace

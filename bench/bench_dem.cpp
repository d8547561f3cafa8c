// DEM performance: particle-steps per second of Lees–Edwards shear at φ = 0.80 (k = η = 1,
// μ = 2, dt = 0.05, skin 0.3) at γ̇ = 10⁻³ and 10⁻² for N = 2000, 8000, 32000 and 10⁵, on one
// and two threads (BM_DemShear/N/threads/rate: rate 3 is γ̇ = 10⁻³, 2 is 10⁻²); and Debian's
// LAMMPS (/usr/bin/lmp, gran/hooke/history, fix deform remap v) on the identical system and
// protocol in the same run (its "Loop time"), serial and on two MPI ranks
// (BM_LammpsShear/N/ranks/rate), so that the ratio is measured on one machine at one moment.
// Peak memory of an N = 10^5 system is reported as a counter. scripts/dem_vs_lammps.sh runs the
// same comparison through the CLI (`dem export-lammps`, `dem shear`).
//
//   ./bench_dem --benchmark_counters_tabular=true
//   ./bench_dem --benchmark_filter='/2000/' --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "rheochaos/dem/lammps.hpp"
#include "rheochaos/dem/protocols.hpp"


namespace dem = rheochaos::dem;

namespace {

const dem::Packing& packing(std::size_t n) {
  static std::map<std::size_t, dem::Packing> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    dem::PackingSettings s;
    s.particles = n;
    s.phi = 0.80;
    s.seed = 1;
    it = cache.emplace(n, dem::prepare_packing(s)).first;
  }
  return it->second;
}

// rate code r: γ̇ = 10^-r
double rate_of(std::int64_t code) { return std::pow(10.0, -static_cast<double>(code)); }
// about 10^6 particle-steps per iteration (at least 50 steps)
std::uint64_t steps_per_iteration(std::size_t n) { return std::max<std::uint64_t>(50, 1000000 / n); }

double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Counters: particle_steps_per_s per wall-clock second; per_cpu_s per CPU second of the
// process (all threads) — on a machine shared with other jobs the two differ, and the CPU-time
// figure is the one comparable between runs.
void BM_DemShear(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const double rate = rate_of(state.range(2));
  const auto& pk = packing(n);
  dem::SimulationSettings s;
  s.threads = threads;
  if (state.range(3) >= 0) s.sort_every = static_cast<std::uint64_t>(state.range(3));
  dem::Simulation sim(pk.particles, pk.box, s);
  sim.set_shear_rate(rate, true);
  sim.run(200);  // leave the start-up
  const std::uint64_t steps_per_it = steps_per_iteration(n);
  const std::uint64_t builds0 = sim.neighbor_builds();
  double wall = 0.0, cpu = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = process_cpu_seconds();
    sim.run(steps_per_it);
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    wall += w;
    cpu += process_cpu_seconds() - c0;
    state.SetIterationTime(w);
  }
  const double steps = static_cast<double>(state.iterations() * steps_per_it);
  const double ps = steps * static_cast<double>(n);
  state.counters["particle_steps_per_s"] = ps / wall;
  state.counters["per_cpu_s"] = ps / cpu;
  state.counters["threads"] = threads > 0 ? threads : dem::default_thread_count();
  state.counters["steps_per_build"] = steps / static_cast<double>(std::max<std::uint64_t>(1, sim.neighbor_builds() - builds0));
}

// Debian's LAMMPS on the same packing and protocol, serial or on `ranks` MPI ranks
// (mpirun -n ranks): 4 × steps_per_iteration steps, timed by LAMMPS itself ("Loop time", setup
// excluded). Skipped if /usr/bin/lmp (or mpirun for ranks > 1) is missing.
void BM_LammpsShear(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto ranks = static_cast<int>(state.range(1));
  const double rate = rate_of(state.range(2));
  if (!std::filesystem::exists("/usr/bin/lmp") || (ranks > 1 && !std::filesystem::exists("/usr/bin/mpirun"))) {
    state.SkipWithError("/usr/bin/lmp or /usr/bin/mpirun not installed");
    return;
  }
  const auto& pk = packing(n);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rheochaos-bench-lmp-" + std::to_string(n) + "-" + std::to_string(ranks) + "-" + std::to_string(state.range(2)));
  std::filesystem::create_directories(dir);
  dem::LammpsDeckSettings ls;
  ls.rate = rate;
  ls.dt = 0.05;
  const std::uint64_t steps = 4 * steps_per_iteration(n);
  ls.strain = static_cast<double>(steps) * rate * ls.dt;
  ls.thermo_every = steps;
  const auto deck = dem::export_lammps(pk.particles, pk.box, ls);
  std::ofstream(dir / "data.dem") << deck.data;
  std::ofstream(dir / "in.dem") << deck.input;
  double loop_seconds = 0.0, cpu_seconds = 0.0;  // LAMMPS' Loop time and Loop time × "% CPU use"
  std::uint64_t total_steps = 0;
  for (auto _ : state) {
    const std::string launcher = ranks > 1 ? "/usr/bin/mpirun -n " + std::to_string(ranks) + " --allow-run-as-root " : "";
    const std::string cmd = "cd " + dir.string() + " && OMP_NUM_THREADS=1 " + launcher +
                            "/usr/bin/lmp -in in.dem -log log.lammps -screen none > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0) {
      state.SkipWithError("lmp failed");
      return;
    }
    std::ifstream log(dir / "log.lammps");
    std::string line;
    double t = -1.0, cpu_use = -1.0;
    while (std::getline(log, line)) {
      if (line.rfind("Loop time of ", 0) == 0) t = std::stod(line.substr(13));
      const auto pos = line.find("% CPU use");
      if (pos != std::string::npos) cpu_use = std::stod(line.substr(0, pos));
    }
    if (t <= 0.0) {
      state.SkipWithError("no Loop time in log.lammps");
      return;
    }
    state.SetIterationTime(t);
    loop_seconds += t;
    cpu_seconds += t * (cpu_use > 0.0 ? cpu_use / 100.0 : 1.0);
    total_steps += deck.steps;
  }
  state.counters["particle_steps_per_s"] = static_cast<double>(total_steps) * static_cast<double>(n) / loop_seconds;
  state.counters["per_cpu_s"] = static_cast<double>(total_steps) * static_cast<double>(n) / cpu_seconds;
  state.counters["threads"] = ranks;
  std::filesystem::remove_all(dir);
}

long peak_rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

long rss_kb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

// Resets the process's peak resident set size (VmHWM) to the current one (Linux ≥ 4.0).
void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

// Memory: an N = 10^5 packing prepared and sheared for 20 steps, re-sorted at step 10 (the sort's
// renumbered pair list is a transient the peak must include). VmHWM is a process-wide high-water
// mark, so after other benchmarks in the same process it would report their peak (68.6 MB after
// BM_DemShear/100000 in one run, against 45 MB alone): it is reset first, and the resident size
// at the start (other benchmarks' cached packings, freed heap) is reported with it.
void BM_DemMemory100k(benchmark::State& state) {
  reset_peak_rss();
  const long start_kb = rss_kb();
  for (auto _ : state) {
    dem::PackingSettings ps;
    ps.particles = 100000;
    ps.phi = 0.80;
    ps.seed = 1;
    const dem::Packing pk = dem::prepare_packing(ps);
    dem::SimulationSettings s;
    s.sort_every = 10;
    dem::Simulation sim(pk.particles, pk.box, s);
    sim.set_shear_rate(0.01, true);
    sim.run(20);
    state.counters["pairs"] = static_cast<double>(sim.pairs().size());
  }
  state.counters["peak_rss_MB"] = static_cast<double>(peak_rss_kb()) / 1024.0;
  state.counters["rss_at_start_MB"] = static_cast<double>(start_kb) / 1024.0;
}

}  // namespace

// Args: N, threads, rate code, sort_every (−1: the default)
BENCHMARK(BM_DemShear)
    ->ArgsProduct({{2000, 8000, 32000, 100000}, {1, 2}, {3, 2}, {-1}})
    ->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
// without re-sorting (the cost of lost locality; the packing starts sorted)
BENCHMARK(BM_DemShear)->Args({32000, 1, 3, 0})->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);
// Args: N, MPI ranks, rate code
BENCHMARK(BM_LammpsShear)
    ->ArgsProduct({{2000, 8000, 32000, 100000}, {1, 2}, {3, 2}})
    ->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DemMemory100k)->Iterations(1)->Unit(benchmark::kMillisecond);

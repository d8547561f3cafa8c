// Accuracy per cost of the PDE integration (issue 8): error against a converged reference
// versus CPU time for fd2, fd4 and spectral at several resolutions and tolerances, as a CSV
// (scripts/plot_accuracy_cost.py draws it). Three studies, every flag pinned here:
//
//   cycle   the limit cycle at L = 10, walls, σ₀ = 0.15 (the README's limit cycle), from the
//           stationary state with the lowest mode perturbed (mode 1, amplitude 1e-3, so every
//           grid starts from the same continuum state), to t = 400, output interval 0.02: the
//           period (upward crossings of ⟨γ̇⟩(t) through its mean over t ≥ 200, cubic
//           interpolation) and the orbit average of ⟨γ̇⟩ over the whole periods in t ≥ 200.
//           Reference: spectral (Chebyshev), 64 points, rtol 1e-10, atol 1e-13.
//   growth  the lowest mode's linear growth rate at L = 10, walls, σ₀ = 0.15, on each grid of
//           the cycle study: the eigenvalue of the semi-discrete Jacobian at stationary flow
//           nearest the continuum Ω(π/L) (the rate the integrator advances; a perturbation
//           small enough to stay linear is below the tolerances' resolution of the state), against
//           the continuum Ω(π/L) of the dispersion relation (stability::flow_growth_rates); the
//           cost column is that grid's cycle run.
//   stats   long-time statistics at L = 60, walls, σ₀ = 0.17, random perturbation 1e-3 seed 1,
//           to t = 400, output interval 1: mean and std of ⟨γ̇⟩ over t ∈ [200, 400] with their
//           standard errors (batch means, 10 batches); agreement with the finest run (fd4, 400
//           points) is judged in standard errors, not relative error (the regime is irregular).
// Common: φ = 0.7975, Γ = 1e-3, relaxation absolute (integrate's default), CVODE, automatic
// linear solver (band for fd, dense for spectral).
//
//   build/bin/bench_pde_accuracy [--study cycle|stats|all] [--output FILE.csv] [--quick]
#include <ctime>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "rheochaos/pde/integrator.hpp"
#include "rheochaos/stability/linear_stability.hpp"

namespace {

using namespace rheochaos;

struct Resolution {
  pde::Scheme scheme;
  int points;
  double rtol;
};

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double load_average() {
  double load = NAN;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = NAN;
    std::fclose(f);
  }
  return load;
}

pde::Run base_run(const Resolution& r, double length, double sigma0, double t_end, double interval) {
  pde::Run run;
  run.problem.phi = 0.7975;
  run.problem.model.Gamma = 1e-3;
  run.problem.model.relaxation_rate = model::RelaxationRate::absolute;
  run.problem.drive = base::Drive::constant(sigma0);
  run.problem.bc = model::BoundaryCondition::stress_both_walls;
  run.grid.scheme = r.scheme;
  run.grid.points = r.points;
  run.grid.length = length;
  run.solver.rtol = r.rtol;
  run.solver.atol = r.rtol * 1e-3;
  run.output.t_end = t_end;
  run.output.interval = interval;
  return run;
}

struct Timed {
  pde::RunOutcome outcome;
  double cpu = 0, wall = 0;
};

Timed timed_run(const pde::Run& run, const pde::Observers& observers = {}) {
  const double c0 = cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  Timed t{pde::integrate(run, observers), 0, 0};
  t.cpu = cpu_seconds() - c0;
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  return t;
}

// ---- cycle: period and orbit average from ⟨γ̇⟩(t) --------------------------------------------
struct Cycle {
  double period = NAN, average = NAN, spread = NAN;
  int crossings = 0;
};

Cycle cycle_of(const std::vector<pde::OutputSample>& samples, double t_from) {
  std::vector<double> t, g;
  for (const auto& s : samples)
    if (s.t >= t_from) {
      t.push_back(s.t);
      g.push_back(s.mean_gdot);
    }
  Cycle c;
  if (t.size() < 8) return c;
  double level = 0;
  for (double x : g) level += x;
  level /= static_cast<double>(g.size());
  // Upward crossings of the level: root of the cubic through samples k−1 … k+2 in [t_k, t_k+1].
  std::vector<double> crossings;
  for (std::size_t k = 1; k + 2 < t.size(); ++k) {
    if (!(g[k] < level && g[k + 1] >= level)) continue;
    auto cubic = [&](double x) {
      double sum = 0;
      for (std::size_t i = k - 1; i <= k + 2; ++i) {
        double term = g[i] - level;
        for (std::size_t j = k - 1; j <= k + 2; ++j)
          if (j != i) term *= (x - t[j]) / (t[i] - t[j]);
        sum += term;
      }
      return sum;
    };
    double lo = t[k], hi = t[k + 1];
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (cubic(mid) < 0 ? lo : hi) = mid;
    }
    crossings.push_back(0.5 * (lo + hi));
  }
  c.crossings = static_cast<int>(crossings.size());
  if (crossings.size() < 3) return c;
  c.period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  double spread = 0;
  for (std::size_t i = 1; i < crossings.size(); ++i)
    spread = std::max(spread, std::fabs(crossings[i] - crossings[i - 1] - c.period));
  c.spread = spread;
  // Orbit average: trapezoid over the samples between the first and last crossing, the partial
  // intervals at both ends linearly interpolated.
  const double a = crossings.front(), b = crossings.back();
  auto value = [&](double x) {
    const auto it = std::upper_bound(t.begin(), t.end(), x);
    const std::size_t i = static_cast<std::size_t>(it - t.begin()) - 1;
    const double f = (x - t[i]) / (t[i + 1] - t[i]);
    return g[i] + f * (g[i + 1] - g[i]);
  };
  double integral = 0, prev_t = a, prev_g = value(a);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] <= a || t[i] >= b) continue;
    integral += 0.5 * (t[i] - prev_t) * (g[i] + prev_g);
    prev_t = t[i];
    prev_g = g[i];
  }
  integral += 0.5 * (b - prev_t) * (value(b) + prev_g);
  c.average = integral / (b - a);
  return c;
}

pde::Run cycle_run(const Resolution& r) {
  auto run = base_run(r, 10.0, 0.15, 400.0, 0.02);
  run.problem.initial.perturbation = {pde::PerturbationKind::mode, 1e-3, 1, 1, {}};
  return run;
}

// ---- growth: the lowest mode's rate ------------------------------------------------------------
// The eigenvalue of the semi-discrete Jacobian at the stationary state nearest the continuum
// Ω(π/L): the growth rate the integrator advances (the time integration adds only its
// tolerance, which a perturbation small enough to stay linear would not resolve).
double discrete_growth_rate(const pde::Run& run, std::complex<double> continuum) {
  auto r = run;
  r.problem.initial.perturbation.kind = pde::PerturbationKind::none;
  r.problem.initial.state = pde::InitialState::stationary_flow;
  const pde::SemiDiscreteSystem system = pde::make_system(r);
  const Eigen::VectorXcd eigenvalues = system.jacobian(0.0, pde::initial_state(r, system)).eigenvalues();
  std::complex<double> best = eigenvalues[0];
  for (const auto& e : eigenvalues)
    if (std::abs(e - continuum) < std::abs(best - continuum)) best = e;
  return best.real();
}

std::complex<double> continuum_growth_rate(double length, double sigma0) {
  const Resolution probe{pde::Scheme::fd2, 50, 1e-6};
  const pde::SemiDiscreteSystem system = pde::make_system(base_run(probe, length, sigma0, 1, 1));
  const auto rates = stability::flow_growth_rates(system.local_dynamics(), sigma0, std::numbers::pi / length);
  return rates.hydrodynamic.real() >= rates.relaxational.real() ? rates.hydrodynamic : rates.relaxational;
}

// ---- stats: batch-means standard errors ---------------------------------------------------------
struct Stats {
  double mean = NAN, std = NAN, mean_error = NAN, std_error = NAN;
};

Stats stats_of(const std::vector<pde::OutputSample>& samples, double from, int batches) {
  std::vector<double> g;
  for (const auto& s : samples)
    if (s.t >= from) g.push_back(s.mean_gdot);
  Stats st;
  if (static_cast<int>(g.size()) < 2 * batches) return st;
  auto moments = [](const double* x, std::size_t n, double& mean, double& sd) {
    mean = 0;
    for (std::size_t i = 0; i < n; ++i) mean += x[i];
    mean /= static_cast<double>(n);
    double v = 0;
    for (std::size_t i = 0; i < n; ++i) v += (x[i] - mean) * (x[i] - mean);
    sd = std::sqrt(v / static_cast<double>(n));
  };
  moments(g.data(), g.size(), st.mean, st.std);
  const std::size_t per = g.size() / static_cast<std::size_t>(batches);
  std::vector<double> means(batches), sds(batches);
  for (int b = 0; b < batches; ++b) moments(g.data() + b * per, per, means[b], sds[b]);
  double m1, s1, m2, s2;
  moments(means.data(), means.size(), m1, s1);
  moments(sds.data(), sds.size(), m2, s2);
  st.mean_error = s1 / std::sqrt(batches - 1.0);
  st.std_error = s2 / std::sqrt(batches - 1.0);
  return st;
}

// ---- output ---------------------------------------------------------------------------------------
struct Writer {
  std::ostream& out;
  void header() {
    out << "study,scheme,points,rtol,atol,quantity,value,reference,relative_error,standard_error,cpu_s,wall_s,steps,"
           "load_average\n";
  }
  void row(const std::string& study, const Resolution& r, const std::string& quantity, double value, double reference,
           double standard_error, const Timed& t) {
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%d,%.0e,%.0e,%s,%.12g,%.12g,%.3e,%.3e,%.4f,%.4f,%ld,%.2f\n", study.c_str(),
                  std::string(pde::to_string(r.scheme)).c_str(), r.points, r.rtol, r.rtol * 1e-3, quantity.c_str(), value,
                  reference, std::fabs(value - reference) / std::fabs(reference), standard_error, t.cpu, t.wall,
                  t.outcome.stats.steps, load_average());
    out << line << std::flush;
    std::cerr << line;
  }
};

std::vector<Resolution> grid(const std::vector<pde::Scheme>& schemes, const std::vector<std::vector<int>>& points,
                             const std::vector<double>& rtols) {
  std::vector<Resolution> out;
  for (std::size_t s = 0; s < schemes.size(); ++s)
    for (int p : points[s])
      for (double rtol : rtols) out.push_back({schemes[s], p, rtol});
  return out;
}

void cycle_study(Writer& w, bool quick) {
  const Resolution ref_res{pde::Scheme::spectral, 64, 1e-10};
  const Timed ref = timed_run(cycle_run(ref_res));
  const Cycle reference = cycle_of(ref.outcome.samples, 200.0);
  std::cerr << "cycle reference: period " << reference.period << " (spread " << reference.spread << ", "
            << reference.crossings << " crossings), average " << reference.average << "\n";
  w.row("cycle", ref_res, "period", reference.period, reference.period, reference.spread, ref);
  w.row("cycle", ref_res, "orbit_average", reference.average, reference.average, 0, ref);
  const auto cases = quick ? grid({pde::Scheme::fd2}, {{100, 200}}, {1e-6})
                           : grid({pde::Scheme::fd2, pde::Scheme::fd4, pde::Scheme::spectral},
                                  {{50, 100, 200, 400, 800}, {25, 50, 100, 200, 400}, {12, 16, 24, 32, 48}},
                                  {1e-4, 1e-6, 1e-8});
  const std::complex<double> omega = continuum_growth_rate(10.0, 0.15);
  std::cerr << "growth: continuum Omega(pi/L) = " << omega.real() << " + " << omega.imag() << "i\n";
  for (const auto& r : cases) {
    const Timed t = timed_run(cycle_run(r));
    const Cycle c = cycle_of(t.outcome.samples, 200.0);
    w.row("cycle", r, "period", c.period, reference.period, c.spread, t);
    w.row("cycle", r, "orbit_average", c.average, reference.average, 0, t);
    // the growth rate on the same grid, with this run's cost
    w.row("growth", r, "growth_rate", discrete_growth_rate(cycle_run(r), omega), omega.real(), 0, t);
  }
}

void stats_study(Writer& w, bool quick) {
  const auto cases = quick ? grid({pde::Scheme::fd2}, {{100, 200}}, {1e-6})
                           : grid({pde::Scheme::fd2, pde::Scheme::spectral, pde::Scheme::fd4},
                                  {{100, 200, 400, 800}, {48, 64, 96, 128}, {50, 75, 100, 200, 400}}, {1e-6});
  std::vector<Stats> results;
  std::vector<Timed> times;
  for (const auto& r : cases) {
    auto run = base_run(r, 60.0, 0.17, 400.0, 1.0);
    run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
    times.push_back(timed_run(run));
    results.push_back(stats_of(times.back().outcome.samples, 200.0, 10));
  }
  // Reference: the finest fd4 run (last); compare in the combined standard error of both.
  const Stats& ref = results.back();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    w.row("stats", cases[i], "mean_gdot", results[i].mean, ref.mean, results[i].mean_error, times[i]);
    w.row("stats", cases[i], "std_gdot", results[i].std, ref.std, results[i].std_error, times[i]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string study = "all", output;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--study" && i + 1 < argc) {
      study = argv[++i];
    } else if (a == "--output" && i + 1 < argc) {
      output = argv[++i];
    } else if (a == "--quick") {
      quick = true;
    } else {
      std::cerr << "usage: bench_pde_accuracy [--study cycle|stats|all] [--output FILE.csv] [--quick]\n";
      return 2;
    }
  }
  if (study != "all" && study != "cycle" && study != "stats") {
    std::cerr << "bench_pde_accuracy: study '" << study << "' is not one of cycle (with growth), stats, all\n";
    return 2;
  }
  std::ofstream file;
  if (!output.empty()) {
    file.open(output);
    if (!file) {
      std::cerr << "cannot write " << output << "\n";
      return 1;
    }
  }
  Writer w{output.empty() ? std::cout : file};
  w.header();
  if (study == "all" || study == "cycle") cycle_study(w, quick);
  if (study == "all" || study == "stats") stats_study(w, quick);
  return 0;
}

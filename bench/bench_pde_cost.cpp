// Cost per time step of the PDE integration against the number of unknowns, as a CSV
// (scripts/plot_cost_per_step.py draws it): CPU and wall µs per step with the load average at
// the time, and — with --instructions — instructions per step counted by valgrind's callgrind
// (this machine has no hardware counters; instruction counts do not depend on its load).
//
// Case (pinned): φ = 0.7975, Γ = 1e-3, |γ̇|/Γ relaxation (absolute), L = 10, rtol 1e-6,
// atol 1e-9, random σ perturbation 1e-3 (seed 1), output interval 1, CVODE unless stated:
//   fd2, fd4     walls, σ₀ = 0.1773, band LU of the analytic Jacobian
//   spectral     periodic (rate control, ⟨γ̇⟩ = 0.05): gmres = FFT J·v + fd2 preconditioner,
//                dense = dense LU of the assembled Fourier Jacobian (the former only way)
//   fd2 / ida    walls, IDA, band
// Set-up is excluded: each case is integrated to t1 and to t2 > t1 and the cost per step is
// (cost(t2) − cost(t1)) / (steps(t2) − steps(t1)). Timing: t1 = 1, t2 = 21 (extended while
// fewer than 1000 steps lie between them: the periodic case settles and takes long steps); instructions
// (valgrind is ~50× slower): t1 = 1, t2 = 5, each run a separate process under
// `valgrind --tool=callgrind`, whose total ("Collected") is read back.
//
//   build/bin/bench_pde_cost [--output FILE.csv] [--instructions] [--quick]
//   build/bin/bench_pde_cost --case fd2,walls,band,cvode,200 --t-end 5   (one run; prints steps)
#include <ctime>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "rheochaos/pde/integrator.hpp"

namespace {

using namespace rheochaos;

struct Case {
  pde::Scheme scheme;
  model::BoundaryCondition bc;
  pde::LinearSolverKind solver;
  pde::IntegratorKind integrator;
  int points;
};

pde::Run make_run(const Case& c, double t_end) {
  pde::Run run;
  run.problem.phi = 0.7975;
  run.problem.model.Gamma = 1e-3;
  run.problem.model.relaxation_rate = model::RelaxationRate::absolute;
  run.problem.drive = base::Drive::constant(0.1773);
  run.problem.bc = c.bc;
  if (c.bc == model::BoundaryCondition::periodic_rate) run.problem.rate = 0.05;
  run.problem.initial.perturbation = {pde::PerturbationKind::random, 1e-3, 1, 1, {}};
  run.grid.scheme = c.scheme;
  run.grid.points = c.points;
  run.grid.length = 10;
  run.solver.rtol = 1e-6;
  run.solver.atol = 1e-9;
  run.solver.linear_solver = c.solver;
  run.solver.integrator = c.integrator;
  run.output.t_end = t_end;
  run.output.interval = std::min(1.0, t_end);
  return run;
}

Case parse_case(const std::string& text) {
  std::stringstream in(text);
  std::string scheme, bc, solver, integrator, points;
  std::getline(in, scheme, ',');
  std::getline(in, bc, ',');
  std::getline(in, solver, ',');
  std::getline(in, integrator, ',');
  std::getline(in, points, ',');
  return {pde::parse_scheme(scheme), model::parse_boundary_condition(bc), pde::parse_linear_solver(solver),
          pde::parse_integrator(integrator), std::stoi(points)};
}

std::string case_text(const Case& c) {
  return std::string(pde::to_string(c.scheme)) + "," + std::string(model::to_string(c.bc)) + "," +
         std::string(pde::to_string(c.solver)) + "," + std::string(pde::to_string(c.integrator)) + "," +
         std::to_string(c.points);
}

// Instructions and steps of one run in a child process under callgrind.
struct Counted {
  double instructions = NAN;
  long steps = 0;
};

Counted callgrind(const std::string& self, const Case& c, double t_end) {
  const std::string command = "valgrind --tool=callgrind --callgrind-out-file=/dev/null " + self + " --case " +
                              case_text(c) + " --t-end " + std::to_string(t_end) + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) throw std::runtime_error("cannot run " + command);
  Counted out;
  std::array<char, 512> line{};
  while (std::fgets(line.data(), line.size(), pipe.get())) {
    const std::string l = line.data();
    if (const auto at = l.find("Collected :"); at != std::string::npos) out.instructions = std::stod(l.substr(at + 11));
    if (l.rfind("steps ", 0) == 0) out.steps = std::stol(l.substr(6));
  }
  if (std::isnan(out.instructions) || out.steps == 0) throw std::runtime_error("no callgrind count from " + command);
  return out;
}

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

struct Cost {
  long steps = 0, rhs = 0;
  double instructions = 0, cpu = 0, wall = 0;
};

Cost measure(const Case& c, double t_end) {
  const pde::Run run = make_run(c, t_end);
  const double c0 = cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  const pde::RunOutcome outcome = pde::integrate(run);
  const auto w1 = std::chrono::steady_clock::now();
  const double c1 = cpu_seconds();
  if (!outcome.completed()) throw std::runtime_error("run failed: " + outcome.reason);
  return {outcome.stats.steps, outcome.stats.rhs_evals, 0.0, c1 - c0, std::chrono::duration<double>(w1 - w0).count()};
}

}  // namespace

int main(int argc, char** argv) {
  std::string output, single;
  bool quick = false, instructions = false;
  double single_t_end = 1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--output" && i + 1 < argc) {
      output = argv[++i];
    } else if (a == "--case" && i + 1 < argc) {
      single = argv[++i];
    } else if (a == "--t-end" && i + 1 < argc) {
      single_t_end = std::stod(argv[++i]);
    } else if (a == "--quick") {
      quick = true;
    } else if (a == "--instructions") {
      instructions = true;
    } else {
      std::cerr << "usage: bench_pde_cost [--output FILE.csv] [--instructions] [--quick] | --case S,BC,SOLVER,INTEGRATOR,POINTS --t-end T\n";
      return 2;
    }
  }
  if (!single.empty()) {
    const pde::RunOutcome outcome = pde::integrate(make_run(parse_case(single), single_t_end));
    std::printf("steps %ld\n", outcome.stats.steps);
    return outcome.completed() ? 0 : 1;
  }
  using BC = model::BoundaryCondition;
  using LS = pde::LinearSolverKind;
  const auto cvode = pde::IntegratorKind::cvode;
  std::vector<Case> cases;
  const std::vector<int> fd_points = quick ? std::vector<int>{100, 200, 400}
                                           : std::vector<int>{100, 200, 400, 800, 1600, 3200, 6400, 10000};
  for (auto scheme : {pde::Scheme::fd2, pde::Scheme::fd4})
    for (int p : fd_points) cases.push_back({scheme, BC::stress_both_walls, LS::band, cvode, p});
  for (int p : fd_points) cases.push_back({pde::Scheme::fd2, BC::stress_both_walls, LS::band, pde::IntegratorKind::ida, p});
  const std::vector<int> spectral_points = quick ? std::vector<int>{64, 128}
                                                 : std::vector<int>{64, 128, 256, 512, 1024, 2048, 4096};
  for (int p : spectral_points) cases.push_back({pde::Scheme::spectral, BC::periodic_rate, LS::gmres, cvode, p});
  for (int p : spectral_points)
    if (p <= 256) cases.push_back({pde::Scheme::spectral, BC::periodic_rate, LS::dense, cvode, p});

  std::ofstream file;
  if (!output.empty()) {
    file.open(output);
    if (!file) {
      std::cerr << "cannot write " << output << "\n";
      return 1;
    }
  }
  std::ostream& out = output.empty() ? std::cout : file;
  out << "# bench_pde_cost: phi=0.7975 Gamma=1e-3 relaxation=absolute L=10 rtol=1e-6 atol=1e-9 "
         "perturbation=random(1e-3, seed 1) output-interval=1; walls sigma0=0.1773; rate 0.05 (spectral)\n";
  out << "scheme,bc,linear_solver,integrator,points,unknowns,steps,rhs_per_step,instructions_per_step,"
         "cpu_us_per_step,wall_us_per_step,load_average\n";
  for (const Case& c : cases) {
    const double t1 = 1.0;
    double t2 = quick ? 5.0 : 21.0;
    (void)measure(c, t1);  // warm-up: one-off costs (FFTW's planner, first allocations)
    const Cost a = measure(c, t1);
    Cost b = measure(c, t2);
    // Near-stationary runs take few, long steps: extend until ≥ 1000 steps are timed.
    while (!quick && b.steps - a.steps < 1000 && t2 < 1000) {
      t2 = 1.0 + 4.0 * (t2 - 1.0);
      b = measure(c, t2);
    }
    const double steps = static_cast<double>(b.steps - a.steps);
    double instructions_per_step = NAN;
    if (instructions) {
      const Counted i1 = callgrind(argv[0], c, 1.0), i2 = callgrind(argv[0], c, 5.0);
      instructions_per_step = (i2.instructions - i1.instructions) / static_cast<double>(i2.steps - i1.steps);
    }
    const auto system = pde::make_system(make_run(c, t1));
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%s,%s,%d,%d,%ld,%.3f,%.0f,%.3f,%.3f,%.2f\n",
                  std::string(pde::to_string(c.scheme)).c_str(), std::string(model::to_string(c.bc)).c_str(),
                  std::string(pde::to_string(c.solver)).c_str(), std::string(pde::to_string(c.integrator)).c_str(),
                  c.points, system.size(), b.steps - a.steps, static_cast<double>(b.rhs - a.rhs) / steps,
                  instructions_per_step, 1e6 * (b.cpu - a.cpu) / steps,
                  1e6 * (b.wall - a.wall) / steps, load_average());
    out << line << std::flush;
    if (!output.empty()) std::cerr << line;
  }
  return 0;
}

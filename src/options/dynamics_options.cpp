#include "rheochaos/options/dynamics_options.hpp"

namespace rheochaos::options {

void add_lyapunov_command_options(OptionTable& t, LyapunovRequest& r) {
  add_run_options(t, r.run);
  t.group("Lyapunov");
  t.text("system", r.system, "model | lorenz (sigma 10, rho 28, beta 8/3) | lorenz96", {"model", "lorenz", "lorenz96"});
  t.integer("size", r.size, "lorenz96: number of variables N (>= 4)");
  t.number("forcing", r.forcing, "lorenz96: forcing F");
  t.integer("exponents", r.settings.exponents, "Number K of exponents, largest first (1 <= K <= system size)");
  add_lyapunov_options(t, r.settings);
  add_progress_option(t, r.progress);
}

std::optional<analysis::ExampleSystem> LyapunovRequest::test_system(analysis::LyapunovSettings& s) const {
  if (system == "model") return std::nullopt;
  const auto& solver = run.run.solver;
  s.integrator.rtol = solver.rtol;
  s.integrator.atol = solver.atol;
  s.integrator.max_step = solver.max_step;
  return system == "lorenz" ? analysis::lorenz() : analysis::lorenz96(size, forcing);
}

void add_classify_options(OptionTable& t, ClassifyRequest& r) {
  add_run_options(t, r.run);
  add_lyapunov_options(t, r.settings.lyapunov);
  t.number("sample-interval", r.settings.sample_interval, "Time between samples of <gdot> (0: 2 pi/(20 onset frequency))");
  add_progress_option(t, r.progress);
}

void add_sweep_options(OptionTable& t, SweepRequest& r) {
  add_run_options(t, r.run);
  add_lyapunov_options(t, r.classification.lyapunov);
  t.number("sample-interval", r.classification.sample_interval,
           "Time between samples of <gdot> (0: 2 pi/(20 onset frequency))");
  t.integer("max-steps", r.classification.lyapunov.integrator.max_steps,
            "Steps per QR interval; a run needing more is a failed row");
  t.group("Sweep");
  t.text("x", r.x, "First axis NAME:FIRST:LAST:POINTS[:lin|log], NAME phi | sigma | gamma | length").required = true;
  t.text("y", r.y, "Second axis, as --x (optional)");
  t.integer("seeds", r.seeds, "Initial conditions per point (perturbation seeds --seed, --seed + 1, ...)");
  t.flag("resume", r.output.resume, "Continue DIR/sweep.csv: rows already there are kept, the others computed");
  t.integer("threads", r.threads, "Worker threads (0: every core; under mpirun one per rank)");
  t.integer("task-index", r.output.task_index, "Job array: this task's index, 0 ... task-count - 1");
  t.integer("task-count", r.output.task_count, "Job array: tasks; each does every task-count-th grid task");
  t.flag("merge", r.merge, "Job array: join the --task-count complete task files into DIR/sweep.csv");
  add_progress_option(t, r.progress);
}

sweep::Settings SweepRequest::build() const {
  if (run.initial != "flow" && run.initial != "jammed") {
    throw std::invalid_argument("--initial " + run.initial + ": a sweep starts from flow or jammed");
  }
  RunRequest base = run;  // each point's start is chosen there: a jammed base is always valid
  if (base.bc != "rate") base.initial = "jammed";
  const auto y_axis = y.empty() ? std::nullopt : std::optional(sweep::parse_axis(y));
  return {base.build(), {sweep::parse_axis(x), y_axis, seeds}, classification,
          run.initial == "jammed" ? sweep::Start::jammed : sweep::Start::flow_where_possible};
}

}  // namespace rheochaos::options

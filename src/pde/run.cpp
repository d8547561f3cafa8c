#include "rheochaos/pde/run.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/pde/integrator.hpp"
#include "ode_adapter.hpp"

namespace rheochaos::pde {
namespace {

using base::format_value;
using model::BoundaryCondition;

[[noreturn]] void bad(const std::string& message) { throw std::invalid_argument(message); }

const State& checked_resume_state(const Run& run, const SemiDiscreteSystem& system) {
  const State& s = run.resume->state;
  base::require_finite("resume time", s.t);
  if (s.t < run.output.t_start || s.t >= run.output.t_end) {
    bad("resume time " + format_value(s.t) + " is outside [t_start, t_end) = [" + format_value(run.output.t_start) +
        ", " + format_value(run.output.t_end) + ")");
  }
  if (static_cast<int>(s.unknowns.size()) != system.size()) {
    bad("resume state has " + std::to_string(s.unknowns.size()) + " unknowns, the system has " +
        std::to_string(system.size()));
  }
  for (double v : s.unknowns) base::require_finite("resume state value", v);
  return s;
}

// The run loop of one call: emits outputs, checks divergence, keeps the samples.
class Loop {
 public:
  Loop(const Run& run, const SemiDiscreteSystem& system, const Observers& observers)
      : run_(run), system_(system), observers_(observers) {
    if (run.resume) outcome_.samples = run.resume->earlier;
  }

  RunOutcome& outcome() { return outcome_; }

  // Reports (t, u) to the observers; false (with the outcome failed) if the state diverged.
  bool emit(double t, const std::vector<double>& u, const SolverStats& stats) {
    const Discretisation& g = system_.discretisation();
    const Fields f = system_.fields(t, u);
    double magnitude = 0.0;
    for (const auto* field : {&f.sigma, &f.w, &f.gdot}) {
      for (double v : *field) magnitude = std::isnan(v) ? v : std::max(magnitude, std::fabs(v));
    }
    const double limit = run_.solver.divergence_limit;
    if (!(magnitude <= limit)) {
      std::string hint;
      if (run_.problem.model.relaxation_rate == model::RelaxationRate::literal) {
        hint = " (the literal relaxation rate gdot/Gamma anti-relaxes where gdot < 0; the regularised "
               "|gdot|/Gamma form, relaxation = absolute, does not)";
      }
      fail(FailureKind::diverged,
           "solution diverging: max |sigma|, |w|, |gdot| = " + format_value(magnitude) +
               " exceeds the divergence limit " + format_value(limit) + " at t = " + format_value(t) + hint,
           t, last_good_);
      return false;
    }
    last_good_ = State{t, u};
    double integral = 0.0;
    const auto& weights = g.quadrature_weights();
    for (std::size_t j = 0; j < weights.size(); ++j) integral += weights[j] * f.gdot[j];
    const auto [smin, smax] = std::minmax_element(f.sigma.begin(), f.sigma.end());
    const auto [gmin, gmax] = std::minmax_element(f.gdot.begin(), f.gdot.end());
    const Snapshot snap{t,     g.nodes(), f.sigma, f.w,   f.gdot, integral / g.length(),
                        integral, system_.plate_index() >= 0 ? f.plate_velocity : integral,
                        *smin, *smax,     *gmin,   *gmax, stats,  u};
    outcome_.samples.push_back({t, snap.mean_gdot});
    for (auto* o : observers_) o->on_output(snap);
    return true;
  }

  void fail(FailureKind kind, std::string reason, double t, State last_good) {
    outcome_.status = RunStatus::failed;
    outcome_.failure = kind;
    outcome_.reason = std::move(reason);
    outcome_.t_reached = t;
    outcome_.final_state = std::move(last_good);
  }

  void set_last_good(State s) { last_good_ = std::move(s); }
  [[nodiscard]] const State& last_good() const { return last_good_; }

 private:
  const Run& run_;
  const SemiDiscreteSystem& system_;
  const Observers& observers_;
  RunOutcome outcome_;
  State last_good_;
};

}  // namespace

std::string_view to_string(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::stopped: return "stopped";
    case RunStatus::failed: return "failed";
  }
  return "completed";
}

std::string_view to_string(FailureKind k) {
  switch (k) {
    case FailureKind::none: return "none";
    case FailureKind::solver: return "solver";
    case FailureKind::diverged: return "diverged";
    case FailureKind::negative_stress: return "negative_stress";
  }
  return "none";
}

void Run::validate() const {
  problem.validate_over(output.t_start, output.t_end);
  grid.validate();
  solver.validate();
  output.validate();
  (void)grid.make_grid(problem.bc, problem.plate_mass);  // too coarse for the scheme
  detail::validate_linear_solver(*this);
}

SemiDiscreteSystem make_system(const Run& run) {
  run.validate();
  const auto& p = run.problem;
  return SemiDiscreteSystem(model::LocalDynamics::at(p.model, p.phi), run.grid.make_grid(p.bc, p.plate_mass), p.drive);
}

std::vector<double> initial_state(const Run& run, const SemiDiscreteSystem& system) {
  return initial_state(run.problem, system, run.output.t_start);
}

std::string state_description(const Run& run) {
  const auto& p = run.problem;
  std::ostringstream out;
  out.precision(17);
  out << "phi=" << p.phi << ", " << p.model.description() << ", bc=" << model::to_string(p.bc);
  if (p.bc == BoundaryCondition::periodic_rate) {
    out << ", rate=" << p.rate;
  } else {
    out << ", sigma0=" << p.drive.value;  // a constant drive: as before drives could vary
    if (!p.drive.is_constant()) out << " (" << p.drive.description() << ")";
  }
  if (p.bc == BoundaryCondition::massive_plate) out << ", plate_mass=" << p.plate_mass;
  out << ", L=" << run.grid.length << ", points=" << run.grid.points << ", scheme=" << to_string(run.grid.scheme)
      << ", unknowns: s=sign(sigma)|sigma|^1/2 and w interleaved per node"
      << (p.bc == BoundaryCondition::massive_plate ? ", then V" : "");
  return out.str();
}

RunOutcome run(const Run& run, const Observers& observers, const std::atomic<bool>* stop) {
  const SemiDiscreteSystem system = make_system(run);
  const Discretisation& g = system.discretisation();
  const bool resumed = run.resume.has_value();
  const double t0 = resumed ? checked_resume_state(run, system).t : run.output.t_start;
  const std::vector<double> u0 = resumed ? run.resume->state.unknowns : initial_state(run, system);
  const auto stop_requested = [&] { return stop != nullptr && stop->load(); };

  Loop loop(run, system, observers);
  RunOutcome& outcome = loop.outcome();
  outcome.t_reached = t0;
  outcome.final_state = State{t0, u0};
  loop.set_last_good(State{t0, u0});

  const RunInfo info{system, run, state_description(run), t0, resumed};
  for (auto* o : observers) o->on_start(info);

  const bool reject = run.problem.model.negative_stress == model::NegativeStress::reject;
  std::vector<int> root_nodes;
  const auto finish = [&]() -> RunOutcome {
    outcome.statistics = run_statistics(outcome.samples, run.output);
    for (auto* o : observers) o->on_finish(outcome);
    return std::move(outcome);
  };
  if (reject) {
    std::vector<double> sigma(g.node_count());
    system.stresses(t0, u0.data(), sigma.data());
    for (int j = 0; j < g.node_count(); ++j) {
      if (g.kind(j) == NodeKind::fixed) continue;
      root_nodes.push_back(j);
      if (sigma[j] < 0) {
        loop.fail(FailureKind::negative_stress,
                  "stress sigma = " + format_value(sigma[j]) + " < 0 at y = " + format_value(g.nodes()[j]) +
                      " in the initial state (t = " + format_value(t0) + "), outside the literal model",
                  t0, State{t0, u0});
        return finish();
      }
    }
  }

  auto solver = detail::make_solver(system, run.solver, t0, u0, root_nodes);
  if (!resumed && !loop.emit(t0, u0, solver->stats())) return finish();
  if (stop_requested()) {
    outcome.status = RunStatus::stopped;
    outcome.stats = solver->stats();
    return finish();
  }
  for (double tout : run.output.times_after(t0)) {
    detail::AdvanceStatus status{};
    try {
      status = solver->advance(tout);
    } catch (const IntegrationError& e) {
      outcome.stats = solver->stats();
      loop.fail(FailureKind::solver, e.what(), e.time(), e.last_good_state());
      return finish();
    }
    const double t = solver->t();
    outcome.stats = solver->stats();
    if (status == detail::AdvanceStatus::root_found) {
      const int j = solver->root_node();
      loop.fail(FailureKind::negative_stress,
                "stress reached sigma = 0 at y = " + format_value(j >= 0 ? g.nodes()[j] : 0.0) + ", t = " +
                    format_value(t) + ": negative stress is outside the literal model (negative_stress = reject)",
                t, State{t, solver->state()});
      return finish();
    }
    if (!loop.emit(t, solver->state(), outcome.stats)) return finish();
    outcome.t_reached = t;
    outcome.final_state = State{t, solver->state()};
    if (stop_requested() && !run.output.is_end(t)) {
      outcome.status = RunStatus::stopped;
      return finish();
    }
  }
  outcome.status = RunStatus::completed;
  return finish();
}

RunOutcome integrate(const Run& settings, const Observers& observers, const std::atomic<bool>* stop) {
  RunOutcome outcome = run(settings, observers, stop);
  if (outcome.status != RunStatus::failed) return outcome;
  if (outcome.failure == FailureKind::negative_stress) {
    throw NegativeStressError(outcome.reason, outcome.t_reached, outcome.final_state);
  }
  throw IntegrationError(outcome.reason, outcome.t_reached, outcome.final_state);
}

}  // namespace rheochaos::pde

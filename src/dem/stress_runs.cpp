// Stress-controlled protocols: the paper's walls geometry driven by σ₀(t), the Lees–Edwards
// cell with rate feedback, and the flow curve γ̇(σ) at a list of stresses (feedback).
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "protocol_loop.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::dem {
namespace detail {

using base::format_value;

RunStatus feedback_segment(Simulation& sim, const FeedbackProtocol& p, bool set_initial_rate, Segment& g,
                           SteadyState& result) {
  if (!sim.box().periodic_y) throw std::invalid_argument("feedback stress control needs a Lees-Edwards box");
  const double dt = sim.settings().dt;
  g.clock_per_step = dt;
  g.total = steps_for(p.t_end, dt);
  if (g.state.step > g.total) {
    throw std::invalid_argument("the state to resume is at t = " + format_value(g.clock()) + " of the run, beyond its t_end " +
                                format_value(p.t_end));
  }
  const double interval = static_cast<double>(p.control_every) * dt;
  const double ly = sim.box().ly;
  const auto take = [&](std::uint64_t k) {
    Sample s = measured_sample(sim, k);
    const double rate = sim.box().rate;
    s.gamma_dot = rate;
    s.wall_velocity = rate * ly;
    s.wall_displacement = s.strain * ly;
    s.sigma_imposed = p.sigma.at(s.time);
    return s;
  };
  // Measure, then move the rate: dγ̇/dt = (σ₀(t) − σ_xy)/feedback_time over the control interval
  // (after a sample at the same step, which shows the rate that produced the measured stress).
  g.control_every = p.control_every;
  g.control = [&](std::uint64_t) {
    const Measurement m = sim.measure();
    const double rate = sim.box().rate;
    sim.set_shear_rate(rate + (p.sigma.at(m.time) - m.sigma_xy) / p.feedback_time * interval, true, false);
  };
  // The controller refers to this segment's protocol (a stress scan's is a temporary).
  struct ControllerReset {
    Segment& segment;
    ~ControllerReset() {
      segment.control_every = 0;
      segment.control = nullptr;
    }
  } reset{g};
  if (g.fresh()) {
    if (set_initial_rate) sim.set_shear_rate(p.initial_rate, true);
    g.begin(take);
  }
  const auto started = std::chrono::steady_clock::now();
  const RunStatus status = g.advance(take);
  result = average_samples(samples_from(g.state, (g.total + 1) / 2), p.blocks);
  result.steps = g.total;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return status;
}

}  // namespace detail

RunOutcome run_walls(const Run<WallsProtocol>& run, const Observers& observers, const std::atomic<bool>* stop) {
  run.validate();
  const WallsProtocol& p = run.protocol;
  RunState state = detail::initial_state(Protocol::walls, run.resume);
  Simulation sim = detail::make_simulation(run.system, run.numerics, run.resume, [&](const Packing& periodic) {
    return make_wall_geometry(periodic, WallSetup{p.layer});
  });
  if (!run.resume) {
    WallDrive w;
    w.enabled = true;
    w.sigma = p.sigma.at(0.0);
    w.mass = p.wall_mass;
    sim.set_wall_drive(w);
  } else if (!sim.wall().enabled || (p.sigma.is_constant() && sim.wall().sigma != p.sigma.value)) {
    throw std::invalid_argument("resumed stress-control run at sigma " + p.sigma.description() +
                                " but the restored state has another drive");
  }
  detail::notify_start(observers, sim, state.started());
  const double dt = sim.settings().dt;
  detail::Segment g{sim, state, run.output, observers, stop};
  g.clock_per_step = dt;
  g.total = detail::steps_for(p.t_end, dt);
  if (state.step > g.total) {
    throw std::invalid_argument("the state to resume is at t = " + base::format_value(g.clock()) +
                                ", beyond the run's t_end " + base::format_value(p.t_end));
  }
  const double gap = wall_gap(sim.particles());
  const auto take = [&](std::uint64_t k) {
    Sample s = detail::measured_sample(sim, k);
    s.wall_velocity = sim.wall().velocity;
    s.wall_displacement = sim.wall().displacement;
    s.gamma_dot = s.wall_velocity / gap;
    s.strain = s.wall_displacement / gap;
    s.sigma_imposed = p.sigma.at(s.time);
    return s;
  };
  // σ₀ at the middle of each step: the wall's impulse over the step is then second-order accurate.
  const auto drive = [&](std::uint64_t) {
    if (!p.sigma.is_constant()) sim.set_wall_stress(p.sigma.at(sim.time() + 0.5 * dt));
  };
  if (g.fresh()) g.begin(take);
  const auto started = std::chrono::steady_clock::now();
  const RunStatus status = g.advance(drive, take);
  SteadyState result = average_samples(detail::samples_from(state, (g.total + 1) / 2), p.blocks);
  result.steps = g.total;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const double clock = g.clock();
  return detail::make_outcome(sim, std::move(state), status, result, clock);
}

RunOutcome run_feedback(const Run<FeedbackProtocol>& run, const Observers& observers, const std::atomic<bool>* stop) {
  run.validate();
  RunState state = detail::initial_state(Protocol::feedback, run.resume);
  Simulation sim = detail::make_simulation(run.system, run.numerics, run.resume);
  detail::notify_start(observers, sim, state.started());
  detail::Segment segment{sim, state, run.output, observers, stop};
  SteadyState result;
  const RunStatus status = detail::feedback_segment(sim, run.protocol, true, segment, result);
  const double clock = segment.clock();
  return detail::make_outcome(sim, std::move(state), status, result, clock);
}

RunOutcome run_stress_scan(const Run<StressScan>& run, const Observers& observers, const std::atomic<bool>* stop) {
  run.validate();
  RunState state = detail::initial_state(Protocol::stress_scan, run.resume);
  Simulation sim = detail::make_simulation(run.system, run.numerics, run.resume);
  return detail::scan_points(sim, std::move(state), run.protocol.sigmas.size(), run.output, observers, stop,
                             [&](std::size_t k, detail::Segment& segment, SteadyState& point) {
                               return detail::feedback_segment(sim, run.protocol.point(k), k == 0, segment, point);
                             });
}

}  // namespace rheochaos::dem

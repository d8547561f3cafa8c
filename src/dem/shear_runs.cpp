// Rate-controlled protocols: Lees–Edwards shear at a fixed rate and the flow curve σ(γ̇) at a
// list of rates, each point continuing from the last state.
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "protocol_loop.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::dem {
namespace detail {

using base::format_value;

RunStatus shear_segment(Simulation& sim, const ShearProtocol& p, Segment& g, SteadyState& result) {
  const double dt = sim.settings().dt;
  g.clock_per_step = std::fabs(p.rate) * dt;
  g.total = steps_for(p.strain, g.clock_per_step);
  const std::uint64_t transient = steps_for(p.transient_strain, g.clock_per_step);
  if (g.state.step > g.total) {
    throw std::invalid_argument("the state to resume is at strain " + format_value(g.clock()) +
                                ", beyond the run's strain " + format_value(p.strain));
  }
  const double ly = sim.box().ly;
  const std::size_t particles = sim.particles().size();
  const auto take = [&](std::uint64_t k) {
    Sample s = measured_sample(sim, k);
    s.gamma_dot = p.rate;
    s.wall_velocity = p.rate * ly;
    s.wall_displacement = s.strain * ly;
    return s;
  };
  if (g.fresh()) {
    sim.set_shear_rate(p.rate, true);
    g.begin(take);
  } else if (sim.box().rate != p.rate) {
    throw std::invalid_argument("resumed shear run at rate " + format_value(p.rate) +
                                " but the restored state shears at " + format_value(sim.box().rate));
  }
  const auto started = std::chrono::steady_clock::now();
  const std::uint64_t first = g.state.step;
  const RunStatus status = g.advance(take);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result = average_samples(samples_from(g.state, transient + 1), p.blocks);
  if (result.samples > 0) {  // the rate is imposed: exact, whatever the number of blocks
    result.gamma_dot.error = 0.0;
    result.gamma_dot.why.reset();
  }
  result.steps = g.total;
  result.wall_seconds = seconds;
  const double done = static_cast<double>(g.state.step - first);
  result.particle_steps_per_s = seconds > 0.0 ? done * static_cast<double>(particles) / seconds : 0.0;
  return status;
}

}  // namespace detail

RunOutcome run_shear(const Run<ShearProtocol>& run, const Observers& observers, const std::atomic<bool>* stop) {
  run.validate();
  RunState state = detail::initial_state(Protocol::shear, run.resume);
  Simulation sim = detail::make_simulation(run.system, run.numerics, run.resume);
  detail::notify_start(observers, sim, state.started());
  detail::Segment segment{sim, state, run.output, observers, stop};
  SteadyState result;
  const RunStatus status = detail::shear_segment(sim, run.protocol, segment, result);
  const double clock = segment.clock();
  return detail::make_outcome(sim, std::move(state), status, result, clock);
}

RunOutcome run_rate_scan(const Run<RateScan>& run, const Observers& observers, const std::atomic<bool>* stop) {
  run.validate();
  RunState state = detail::initial_state(Protocol::rate_scan, run.resume);
  Simulation sim = detail::make_simulation(run.system, run.numerics, run.resume);
  return detail::scan_points(sim, std::move(state), run.protocol.rates.size(), run.output, observers, stop,
                             [&](std::size_t k, detail::Segment& segment, SteadyState& point) {
                               return detail::shear_segment(sim, run.protocol.point(k), segment, point);
                             });
}

}  // namespace rheochaos::dem

#pragma once
// The step loop the DEM protocols share (internal to src/dem): steps, samples, field reports,
// progress, checkpoints and the stop flag, in the order observer.hpp documents, plus the
// pieces every protocol run needs (simulation from settings or a resume state, the outcome).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include "rheochaos/dem/observer.hpp"
#include "rheochaos/dem/protocol_runs.hpp"
#include "rheochaos/dem/run_settings.hpp"

namespace rheochaos::dem::detail {

// Steps to cover `span` of the clock at `per_step` per step; a span that is a whole number of
// steps up to rounding gives that number.
[[nodiscard]] std::uint64_t steps_for(double span, double per_step);

// What observers are told of the progress: offset + scale · (step / total).
struct Progress {
  double offset = 0.0;
  double scale = 1.0;
};

struct Segment {
  Segment(Simulation& s, RunState& r, const OutputSchedule& o, const Observers& obs, const std::atomic<bool>* flag)
      : sim(s), state(r), output(o), observers(obs), stop(flag) {}

  Simulation& sim;
  RunState& state;
  const OutputSchedule& output;
  const Observers& observers;
  const std::atomic<bool>* stop;
  double clock_per_step = 1.0;  // |rate|·dt (strain) or dt (time)
  std::uint64_t total = 0;      // steps of the run (point)
  Progress progress;
  bool fields = true;           // report fields (flow curves do not)
  // A controller acting on the simulation after every control_every-th step (0: none), after
  // that step's sample: a feedback loop with its own clock, independent of the sampling.
  std::uint64_t control_every = 0;
  std::function<void(std::uint64_t)> control;

  [[nodiscard]] bool stop_requested() const { return stop != nullptr && stop->load(std::memory_order_relaxed); }
  // A segment is fresh until its start (the step-0 sample) has been recorded.
  [[nodiscard]] bool fresh() const { return state.step == 0 && state.samples.empty(); }
  [[nodiscard]] double clock() const { return static_cast<double>(state.step) * clock_per_step; }

  void offer_checkpoint() {
    state.simulation = sim.snapshot();
    state.clock = clock();
    for (auto* o : observers) o->on_checkpoint(state);
  }

  template <class TakeSample>
  void record_sample(std::uint64_t k, TakeSample& take) {
    state.samples.push_back(take(k));
    for (auto* o : observers) o->on_sample(sim, state.samples.back());
  }

  [[nodiscard]] bool fields_due(std::uint64_t k) const {
    const double every = output.fields_every;
    if (!fields || every <= 0.0) return false;
    const double now = static_cast<double>(k) * clock_per_step;
    return now >= static_cast<double>(state.next_field) * every - 1e-9 * every;
  }

  void report_fields(std::uint64_t k) {
    if (!fields_due(k)) return;
    const double now = static_cast<double>(k) * clock_per_step;
    for (auto* o : observers) o->on_fields(sim, now);
    state.next_field = static_cast<std::uint64_t>(std::floor(now / output.fields_every + 1e-9)) + 1;
  }

  // The start of a fresh segment: the step-0 sample and fields.
  template <class TakeSample>
  void begin(TakeSample&& take) {
    record_sample(0, take);
    report_fields(0);
  }

  // Steps state.step + 1 … total. before_step(k) runs before step k (a time-dependent drive);
  // take_sample(k) measures after step k on sampling steps. Stopped if the stop flag is seen.
  template <class BeforeStep, class TakeSample>
  RunStatus advance(BeforeStep&& before_step, TakeSample&& take) {
    const Schedule when = schedule();
    for (std::uint64_t k = state.step + 1; k <= total; ++k) {
      if (stop_requested()) return RunStatus::stopped;
      before_step(k);
      sim.step();
      after_step(k, when, take);
    }
    return RunStatus::completed;
  }

  // The same without a per-step drive: the steps between two events (sample, fields, progress,
  // checkpoint, end) go to Simulation::run in one call (which keeps its threads and fuses the
  // steps; bit for bit the same as single steps). The stop flag is polled before each such run.
  template <class TakeSample>
  RunStatus advance(TakeSample&& take) {
    const Schedule when = schedule();
    for (std::uint64_t k = state.step + 1; k <= total; ++k) {
      if (stop_requested()) return RunStatus::stopped;
      std::uint64_t last = k;
      while (last < total && !event_after(last, when)) ++last;
      sim.run(last - k + 1);
      k = last;
      after_step(k, when, take);
    }
    return RunStatus::completed;
  }

 private:
  struct Schedule {
    std::uint64_t report = 1;            // progress every `report` steps
    std::uint64_t checkpoint_steps = 0;  // 0: no periodic checkpoints
  };

  [[nodiscard]] Schedule schedule() const {
    Schedule w;
    w.report = std::max<std::uint64_t>(1, total / 200);
    w.checkpoint_steps =
        output.checkpoint_every > 0.0
            ? std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(output.checkpoint_every / clock_per_step)))
            : 0;
    return w;
  }

  [[nodiscard]] bool event_after(std::uint64_t k, const Schedule& w) const {
    return k >= total || k % output.sample_every == 0 || fields_due(k) || k % w.report == 0 ||
           (w.checkpoint_steps > 0 && k % w.checkpoint_steps == 0) || (control_every > 0 && k % control_every == 0);
  }

  template <class TakeSample>
  void after_step(std::uint64_t k, const Schedule& w, TakeSample& take) {
    state.step = k;
    if (k % output.sample_every == 0) record_sample(k, take);
    if (control_every > 0 && k % control_every == 0) control(k);
    report_fields(k);
    if (k % w.report == 0) {
      const double fraction = progress.offset + progress.scale * static_cast<double>(k) / static_cast<double>(total);
      for (auto* o : observers) o->on_progress(fraction);
    }
    if (w.checkpoint_steps > 0 && k % w.checkpoint_steps == 0 && k < total) offer_checkpoint();
  }
};

// The measured part of a sample (time, strain, stresses, Z, sliding fraction) after step k.
[[nodiscard]] Sample measured_sample(const Simulation& sim, std::uint64_t k);

// A fresh state of `protocol`, or the resume state after checking it is of that protocol.
[[nodiscard]] RunState initial_state(Protocol protocol, const std::optional<RunState>& resume);

// The simulation: restored from the resume state (no packing prepared) or built from the
// system's packing, turned into the walls geometry by `geometry` if given.
[[nodiscard]] Simulation make_simulation(const SystemSettings& system, const NumericsSettings& numerics,
                                         const std::optional<RunState>& resume,
                                         const std::function<Packing(const Packing&)>& geometry = {});

void notify_start(const Observers& observers, const Simulation& sim, bool resumed);

// The outcome: the final state (snapshot taken now), the result and the final measurement.
[[nodiscard]] RunOutcome make_outcome(Simulation& sim, RunState&& state, RunStatus status, const SteadyState& result,
                                      double clock);

// The samples of `state` from step `first_step` on.
[[nodiscard]] std::vector<Sample> samples_from(const RunState& state, std::uint64_t first_step);

// Segments shared by single runs and flow curves; the result gets the averages of the window.
RunStatus shear_segment(Simulation& sim, const ShearProtocol& p, Segment& segment, SteadyState& result);
RunStatus feedback_segment(Simulation& sim, const FeedbackProtocol& p, bool set_initial_rate, Segment& segment,
                           SteadyState& result);

// A flow curve: points state.points.size() … n − 1, each by run_point(k, segment, point) on a
// segment continuing the simulation, then on_point and a checkpoint. A stop request is honoured
// between points and within them.
template <class RunPoint>
RunOutcome scan_points(Simulation& sim, RunState&& state, std::size_t n, const OutputSchedule& output,
                       const Observers& observers, const std::atomic<bool>* stop, RunPoint&& run_point) {
  if (output.fields_every > 0.0) throw std::invalid_argument("flow curves report no fields (fields interval must be 0)");
  if (state.points.size() > n) {
    throw std::invalid_argument("the state to resume has " + std::to_string(state.points.size()) +
                                " points, the scan only " + std::to_string(n));
  }
  notify_start(observers, sim, state.started());
  RunStatus status = RunStatus::completed;
  double clock = 0.0;
  while (state.points.size() < n) {
    const std::size_t k = state.points.size();
    Segment segment{sim, state, output, observers, stop};
    segment.progress = {static_cast<double>(k) / static_cast<double>(n), 1.0 / static_cast<double>(n)};
    segment.fields = false;
    if (segment.fresh() && segment.stop_requested()) {
      status = RunStatus::stopped;
      break;
    }
    SteadyState point;
    status = run_point(k, segment, point);
    clock = segment.clock();
    if (status == RunStatus::stopped) break;
    state.points.push_back(point);
    state.samples.clear();
    state.step = 0;
    state.next_field = 0;
    clock = 0.0;
    for (auto* o : observers) o->on_point(state.points.back(), k);
    segment.offer_checkpoint();
  }
  return make_outcome(sim, std::move(state), status, SteadyState{}, clock);
}

}  // namespace rheochaos::dem::detail

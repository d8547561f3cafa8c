// The DEM protocols as library calls: a stopped run resumed in-process (through the checkpoint
// layout) is bit for bit the uninterrupted one, for shear, walls, feedback and both flow curves;
// the stop outcome; resume rules (extension, a state beyond the run's end, another protocol);
// the checkpoint layout (named arrays, the old positional layout refused); time-dependent
// stress drives on the walls (a step changes γ̇ only after t_change, σ₀(t) reaches the wall).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "rheochaos/dem/checkpoint_layout.hpp"
#include "rheochaos/dem/protocol_runs.hpp"

namespace rheochaos::dem {
namespace {

const Packing& small_packing() {
  static const Packing pk = [] {
    PackingSettings s;
    s.particles = 240;
    s.phi = 0.8;
    s.seed = 7;
    return prepare_packing(s);
  }();
  return pk;
}

template <class P>
dem::Run<P> small_run(P protocol) {
  dem::Run<P> run;
  run.system.configuration = small_packing();
  run.numerics.threads = 1;
  run.output.sample_every = 10;
  run.protocol = protocol;
  return run;
}

ShearProtocol shear(double strain) {
  ShearProtocol p;
  p.rate = 0.02;
  p.strain = strain;
  p.transient_strain = 0.1;
  p.blocks = 4;
  return p;
}

// Requests a stop once a sample at or after `step` (or after `points` points) has been taken,
// and counts what the run reported.
class Stopper final : public Observer {
 public:
  explicit Stopper(std::uint64_t step = 0, std::size_t points = 0) : step_(step), points_(points) {}
  void on_sample(const Simulation&, const Sample& s) override {
    ++samples;
    if (step_ > 0 && s.step >= step_) flag.store(true);
  }
  void on_fields(const Simulation&, double clock) override { field_clocks.push_back(clock); }
  void on_checkpoint(const RunState& state) override {
    ++checkpoints;
    last_checkpoint = state;
  }
  void on_point(const SteadyState&, std::size_t k) override {
    if (points_ > 0 && k + 1 >= points_) flag.store(true);
  }
  std::atomic<bool> flag{false};
  int samples = 0, checkpoints = 0;
  std::vector<double> field_clocks;
  std::optional<RunState> last_checkpoint;

 private:
  std::uint64_t step_;
  std::size_t points_;
};

// Through the checkpoint layout, as a file would store it.
RunState round_trip(const RunState& s) { return from_checkpoint_record(to_checkpoint_record(s)); }

void expect_same_samples(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].step, b[k].step) << k;
    ASSERT_EQ(a[k].time, b[k].time) << k;
    ASSERT_EQ(a[k].sigma_xy, b[k].sigma_xy) << k;
    ASSERT_EQ(a[k].gamma_dot, b[k].gamma_dot) << k;
    ASSERT_EQ(a[k].pressure, b[k].pressure) << k;
  }
}

// Equal, NaN equal to NaN (an error bar that could not be estimated).
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void expect_same_points(const std::vector<SteadyState>& a, const std::vector<SteadyState>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].gamma_dot.mean, b[k].gamma_dot.mean) << k;
    EXPECT_EQ(a[k].sigma_xy.mean, b[k].sigma_xy.mean) << k;
    EXPECT_TRUE(same(a[k].sigma_xy.error, b[k].sigma_xy.error)) << k;
    EXPECT_EQ(a[k].pressure.mean, b[k].pressure.mean) << k;
    EXPECT_EQ(a[k].samples, b[k].samples) << k;
    EXPECT_EQ(a[k].steps, b[k].steps) << k;
  }
}

}  // namespace

TEST(DemProtocols, StoppedShearResumedInProcessIsTheUninterruptedRun) {
  auto run = small_run(shear(0.5));
  run.output.fields_every = 0.1;
  Stopper all;
  const auto full = run_shear(run, {&all});
  ASSERT_EQ(full.status, RunStatus::completed);
  EXPECT_EQ(all.field_clocks.size(), 6u);  // strain 0, 0.1, …, 0.5

  Stopper first(230);  // stops after the sample at step 230 (strain 0.23)
  const auto stopped = run_shear(run, {&first}, &first.flag);
  ASSERT_EQ(stopped.status, RunStatus::stopped);
  EXPECT_EQ(stopped.state.step, 230u);
  EXPECT_NEAR(stopped.clock, 0.23, 1e-12);
  run.resume = round_trip(stopped.state);
  Stopper second;
  const auto resumed = run_shear(run, {&second});
  ASSERT_EQ(resumed.status, RunStatus::completed);
  EXPECT_EQ(state_hash(full.state.simulation.particles), state_hash(resumed.state.simulation.particles));
  expect_same_samples(full.state.samples, resumed.state.samples);
  EXPECT_EQ(full.result.sigma_xy.mean, resumed.result.sigma_xy.mean);
  EXPECT_EQ(full.result.sigma_xy.error, resumed.result.sigma_xy.error);
  // the field times are split between the two parts without a repeat or a gap
  std::vector<double> clocks = first.field_clocks;
  clocks.insert(clocks.end(), second.field_clocks.begin(), second.field_clocks.end());
  EXPECT_EQ(clocks, all.field_clocks);
  EXPECT_EQ(first.samples + second.samples, all.samples);
}

TEST(DemProtocols, StopOutcomeAndResumeRules) {
  auto run = small_run(shear(0.4));
  std::atomic<bool> stop{true};  // before the first step: nothing done
  const auto none = run_shear(run, {}, &stop);
  EXPECT_EQ(none.status, RunStatus::stopped);
  EXPECT_EQ(none.state.step, 0u);
  EXPECT_EQ(none.state.samples.size(), 1u);  // the initial sample

  const auto short_run = run_shear(run);
  ASSERT_EQ(short_run.status, RunStatus::completed);
  // a longer run continues a finished one: the same as running it in one go
  auto longer = small_run(shear(0.7));
  const auto direct = run_shear(longer);
  longer.resume = short_run.state;
  const auto extended = run_shear(longer);
  EXPECT_EQ(state_hash(direct.state.simulation.particles), state_hash(extended.state.simulation.particles));
  EXPECT_EQ(direct.result.sigma_xy.mean, extended.result.sigma_xy.mean);
  // a state beyond the run's end is refused, naming both strains
  auto shorter = small_run(shear(0.3));
  shorter.resume = short_run.state;
  try {
    (void)run_shear(shorter);
    ADD_FAILURE() << "a state beyond the end was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("beyond the run's strain 0.3"), std::string::npos) << e.what();
  }
  // a state of another protocol or rate is refused
  auto walls = small_run(WallsProtocol{});
  walls.resume = short_run.state;
  EXPECT_THROW((void)run_walls(walls), std::invalid_argument);
  auto other_rate = small_run(shear(0.7));
  other_rate.protocol.rate = 0.03;
  other_rate.resume = short_run.state;
  EXPECT_THROW((void)run_shear(other_rate), std::invalid_argument);
  // bad settings name the value
  auto bad = small_run(shear(0.4));
  bad.protocol.blocks = 1;
  EXPECT_THROW((void)run_shear(bad), std::invalid_argument);
}

TEST(DemProtocols, ErrorBarSaysWhyWhenItCannotBeEstimated) {
  auto run = small_run(shear(0.2));
  run.output.sample_every = 50;  // 2 samples after the transient for 4 blocks
  const auto r = run_shear(run).result;
  EXPECT_TRUE(std::isfinite(r.sigma_xy.mean));
  EXPECT_TRUE(std::isnan(r.sigma_xy.error));
  ASSERT_TRUE(r.sigma_xy.why.has_value());
  EXPECT_NE(r.sigma_xy.why->find("fewer than the 4 blocks"), std::string::npos) << *r.sigma_xy.why;
}

TEST(DemProtocols, RateScanStoppedBetweenAndWithinPointsResumesBitForBit) {
  RateScan scan;
  scan.rates = {0.02, 0.05, 0.1};
  scan.strain = 0.25;
  scan.transient_strain = 0.05;
  scan.blocks = 4;
  auto run = small_run(scan);
  Stopper all;
  const auto full = run_rate_scan(run, {&all});
  ASSERT_EQ(full.state.points.size(), 3u);
  EXPECT_EQ(all.checkpoints, 3);  // one after every point
  EXPECT_EQ(full.state.points[0].gamma_dot.mean, 0.02);
  EXPECT_EQ(full.state.points[0].gamma_dot.error, 0.0);  // imposed
  EXPECT_GT(full.state.points[2].sigma_xy.mean, full.state.points[0].sigma_xy.mean);

  Stopper after_one(0, 1);
  const auto part = run_rate_scan(run, {&after_one}, &after_one.flag);
  ASSERT_EQ(part.status, RunStatus::stopped);
  ASSERT_EQ(part.state.points.size(), 1u);
  EXPECT_EQ(part.state.step, 0u);
  run.resume = round_trip(part.state);
  Stopper within(60);  // the second point stopped at its step 60
  const auto part2 = run_rate_scan(run, {&within}, &within.flag);
  ASSERT_EQ(part2.status, RunStatus::stopped);
  EXPECT_EQ(part2.state.points.size(), 1u);
  EXPECT_EQ(part2.state.step, 60u);
  run.resume = round_trip(part2.state);
  const auto rest = run_rate_scan(run);
  ASSERT_EQ(rest.status, RunStatus::completed);
  expect_same_points(full.state.points, rest.state.points);
  EXPECT_EQ(state_hash(full.state.simulation.particles), state_hash(rest.state.simulation.particles));
}

TEST(DemProtocols, StressScanResumedWithinAPointIsBitForBit) {
  StressScan scan;
  scan.sigmas = {0.005, 0.01};
  scan.time_per_point = 40.0;
  scan.blocks = 4;
  auto run = small_run(scan);
  const auto full = run_stress_scan(run);
  ASSERT_EQ(full.state.points.size(), 2u);
  EXPECT_EQ(full.state.points[1].sigma_imposed, 0.01);
  Stopper within(500);  // second point (800 steps each), step 500
  Stopper first_point(0, 1);
  const auto part = run_stress_scan(run, {&first_point}, &first_point.flag);
  ASSERT_EQ(part.state.points.size(), 1u);
  run.resume = round_trip(part.state);
  const auto part2 = run_stress_scan(run, {&within}, &within.flag);
  ASSERT_EQ(part2.status, RunStatus::stopped);
  EXPECT_EQ(part2.state.step, 500u);
  run.resume = round_trip(part2.state);
  const auto rest = run_stress_scan(run);
  expect_same_points(full.state.points, rest.state.points);
  EXPECT_EQ(state_hash(full.state.simulation.particles), state_hash(rest.state.simulation.particles));
}

TEST(DemProtocols, WallsAndFeedbackResumeBitForBitWithPeriodicCheckpoints) {
  WallsProtocol walls;
  walls.sigma = base::Drive::step(0.01, 0.02, 10.0);
  walls.t_end = 20.0;
  auto run = small_run(walls);
  run.output.checkpoint_every = 6.0;  // at t = 6, 12, 18
  Stopper counting;
  const auto full = run_walls(run, {&counting});
  EXPECT_EQ(counting.checkpoints, 3);
  ASSERT_TRUE(counting.last_checkpoint);
  EXPECT_NEAR(counting.last_checkpoint->clock, 18.0, 1e-9);
  run.resume = round_trip(*counting.last_checkpoint);  // as after a kill at t > 18
  const auto resumed = run_walls(run);
  EXPECT_EQ(state_hash(full.state.simulation.particles), state_hash(resumed.state.simulation.particles));
  expect_same_samples(full.state.samples, resumed.state.samples);
  EXPECT_EQ(full.result.gamma_dot.mean, resumed.result.gamma_dot.mean);

  FeedbackProtocol feedback;
  feedback.sigma = base::Drive::constant(0.01);
  feedback.t_end = 30.0;
  auto frun = small_run(feedback);
  const auto ffull = run_feedback(frun);
  Stopper stop_at(330);
  const auto fpart = run_feedback(frun, {&stop_at}, &stop_at.flag);
  ASSERT_EQ(fpart.status, RunStatus::stopped);
  frun.resume = round_trip(fpart.state);
  const auto fresumed = run_feedback(frun);
  EXPECT_EQ(state_hash(ffull.state.simulation.particles), state_hash(fresumed.state.simulation.particles));
  expect_same_samples(ffull.state.samples, fresumed.state.samples);
}

// The feedback controller has its own clock: the output's sampling does not change the
// trajectory (it used to update the rate once per sample, so --sample-every changed the run),
// while the controller's interval does.
TEST(DemProtocols, FeedbackTrajectoryDoesNotDependOnTheSampling) {
  FeedbackProtocol feedback;
  feedback.sigma = base::Drive::constant(0.01);
  feedback.t_end = 20.0;
  feedback.control_every = 20;
  auto coarse = small_run(feedback);
  coarse.output.sample_every = 20;
  auto fine = coarse;
  fine.output.sample_every = 5;
  const auto a = run_feedback(coarse), b = run_feedback(fine);
  EXPECT_EQ(state_hash(a.state.simulation.particles), state_hash(b.state.simulation.particles));
  ASSERT_EQ(b.state.samples.size(), 4 * (a.state.samples.size() - 1) + 1);
  for (std::size_t i = 0; i < a.state.samples.size(); ++i) {
    EXPECT_EQ(a.state.samples[i].gamma_dot, b.state.samples[4 * i].gamma_dot) << i;
    EXPECT_EQ(a.state.samples[i].sigma_xy, b.state.samples[4 * i].sigma_xy) << i;
  }
  auto faster = coarse;
  faster.protocol.control_every = 10;
  EXPECT_NE(run_feedback(faster).state.samples.back().gamma_dot, a.state.samples.back().gamma_dot);
  faster.protocol.control_every = 0;
  EXPECT_THROW((void)run_feedback(faster), std::invalid_argument);
}

// A stress step on the walls: identical to the constant drive until t_change, a faster flow
// after it; the applied stress of every sample is σ₀(t), and the wall carries σ₀ at the middle of
// the last step.
TEST(DemProtocols, StressStepOnTheWallsChangesTheFlowAfterTheStep) {
  PackingSettings ps;
  ps.particles = 400;
  ps.phi = 0.8;
  ps.seed = 2;
  WallsProtocol constant;
  constant.sigma = base::Drive::constant(0.01);
  constant.t_end = 200.0;
  dem::Run<WallsProtocol> run;
  run.system.configuration = prepare_packing(ps);
  run.numerics.threads = 1;
  run.protocol = constant;
  const auto before = run_walls(run);
  run.protocol.sigma = base::Drive::step(0.01, 0.03, 90.0);
  const auto stepped = run_walls(run);
  const auto& a = before.state.samples;
  const auto& b = stepped.state.samples;
  ASSERT_EQ(a.size(), b.size());
  const auto mean_rate = [](const std::vector<Sample>& s, double t0, double t1) {
    double sum = 0.0;
    int n = 0;
    for (const auto& x : s) {
      if (x.time >= t0 && x.time < t1) {
        sum += x.gamma_dot;
        ++n;
      }
    }
    return sum / n;
  };
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(b[k].sigma_imposed, run.protocol.sigma.at(b[k].time)) << k;
    if (a[k].time < 90.0 - 0.5 * run.numerics.dt) {
      ASSERT_EQ(a[k].wall_velocity, b[k].wall_velocity) << a[k].time;
    }
  }
  const double after_constant = mean_rate(a, 150.0, 200.0);
  const double after_step = mean_rate(b, 150.0, 200.0);
  EXPECT_GT(after_step, 1.5 * after_constant) << after_constant << " -> " << after_step;
  EXPECT_GT(after_step, 1.5 * mean_rate(b, 40.0, 90.0));
  std::printf("walls, sigma 0.01 -> 0.03 at t = 90: mean gamma_dot %.4g (t in [40, 90)), %.4g (t in [150, 200)); "
              "constant 0.01: %.4g\n", mean_rate(b, 40.0, 90.0), after_step, after_constant);
  EXPECT_EQ(stepped.state.simulation.wall.sigma, 0.03);
  EXPECT_NEAR(stepped.result.sigma_imposed, 0.03, 1e-12);  // window t >= 100: all after the step
}

TEST(DemProtocols, OscillatingDriveReachesTheWall) {
  WallsProtocol p;
  p.sigma = base::Drive::oscillation(0.01, 0.005, 0.2);
  p.t_end = 10.0;
  auto run = small_run(p);
  const auto out = run_walls(run);
  const double dt = run.numerics.dt;
  // the wall's applied stress is σ₀ at the middle of the last step
  EXPECT_DOUBLE_EQ(out.state.simulation.wall.sigma, p.sigma.at(out.state.simulation.time - 0.5 * dt));
  for (const auto& s : out.state.samples) EXPECT_EQ(s.sigma_imposed, p.sigma.at(s.time));
}

TEST(DemCheckpointLayout, NamedArraysRoundTripAndTheOldLayoutIsRefused) {
  RateScan scan;
  scan.rates = {0.05, 0.1};
  scan.strain = 0.1;
  scan.transient_strain = 0.02;
  scan.blocks = 50;  // too many for the samples: errors with a reason
  auto run = small_run(scan);
  Stopper mid(10);
  Stopper one(0, 1);
  const auto a = run_rate_scan(run, {&one}, &one.flag);
  run.resume = a.state;
  const auto b = run_rate_scan(run, {&mid}, &mid.flag);
  const RunState& s = b.state;
  ASSERT_EQ(s.points.size(), 1u);
  ASSERT_TRUE(s.points[0].sigma_xy.why.has_value());
  const auto record = to_checkpoint_record(s);
  for (const char* name : {"particle.x", "particle.group", "pair.xi", "pair.incident", "box.shift", "wall.velocity",
                           "simulation.steps", "run.step", "run.clock", "sample.sigma_xy", "point.sigma_xy.error"}) {
    EXPECT_NE(record.array(name), nullptr) << name;
  }
  const RunState t = from_checkpoint_record(record);
  EXPECT_EQ(t.protocol, Protocol::rate_scan);
  EXPECT_EQ(t.step, s.step);
  EXPECT_EQ(t.clock, s.clock);
  EXPECT_EQ(t.simulation.particles.x, s.simulation.particles.x);
  EXPECT_EQ(t.simulation.pairs.xi, s.simulation.pairs.xi);
  EXPECT_EQ(t.simulation.pairs.incident, s.simulation.pairs.incident);
  EXPECT_EQ(t.simulation.box.shift, s.simulation.box.shift);
  expect_same_samples(t.samples, s.samples);
  expect_same_points(t.points, s.points);
  EXPECT_EQ(t.points[0].sigma_xy.why, s.points[0].sigma_xy.why);
  // a missing array is named
  auto damaged = record;
  damaged.arrays.erase(damaged.arrays.begin() + 3);
  try {
    (void)from_checkpoint_record(damaged);
    ADD_FAILURE() << "damaged record accepted";
  } catch (const CheckpointLayoutError& e) {
    EXPECT_NE(std::string(e.what()).find(record.arrays[3].first), std::string::npos) << e.what();
  }
  // the positional layout of 0.1 (an array 'scalars', no layout text) is refused, saying so
  CheckpointRecord old;
  old.arrays.emplace_back("y", std::vector<double>{1.0});
  old.arrays.emplace_back("scalars", std::vector<double>(16, 0.0));
  try {
    (void)from_checkpoint_record(old);
    ADD_FAILURE() << "old layout accepted";
  } catch (const CheckpointLayoutError& e) {
    EXPECT_NE(std::string(e.what()).find("rheochaos 0.1"), std::string::npos) << e.what();
  }
}

}  // namespace rheochaos::dem

// recording::run_recorded: a model run with its files, stopped and resumed from its directory,
// reports the statistics of the uninterrupted run (computed from the stored series plus the new
// outputs), writes the same rows, and a finished run resumed again changes nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <sstream>

#include "io_test_support.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/time_series_writer.hpp"
#include "rheochaos/recording/pde_recorded_run.hpp"

using namespace rheochaos;
using io_test::TempDir;

namespace {

pde::Run oscillating_run() {
  pde::Run run;  // φ = 0.7975, walls
  run.grid.scheme = pde::Scheme::fd2;  // pinned (the former default scheme)
  run.problem.drive = base::Drive::constant(0.15);  // inside the unstable window: <gdot> oscillates
  run.problem.model.relaxation_rate = model::RelaxationRate::absolute;
  run.grid.points = 48;
  run.output.t_end = 30;
  run.solver.rtol = 1e-9;
  run.solver.atol = 1e-11;
  return run;
}

struct StopAfter : pde::Observer {
  std::atomic<bool>* flag;
  int left;
  StopAfter(std::atomic<bool>* f, int n) : flag(f), left(n) {}
  void on_output(const pde::Snapshot&) override {
    if (--left <= 0) flag->store(true);
  }
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(PdeRecording, StopAndResumeFromTheDirectoryGiveTheUninterruptedStatistics) {
  TempDir tmp("pde-recording");
  const auto run = oscillating_run();
  recording::PdeOutputSettings out;
  out.directory = tmp / "whole";
  const auto whole = recording::run_recorded(run, out);
  ASSERT_TRUE(whole.outcome.completed());
  ASSERT_EQ(whole.outcome.statistics.samples, 16);
  EXPECT_EQ(io::read_time_series(tmp / "whole" / "time_series.csv").size(), 31u);

  out.directory = tmp / "split";
  std::atomic<bool> stop{false};
  StopAfter stopper(&stop, 21);  // rows t = 0 … 20: inside the statistics window
  const auto first = recording::run_recorded(run, out, {&stopper}, &stop);
  ASSERT_EQ(first.outcome.status, pde::RunStatus::stopped);
  ASSERT_EQ(first.outcome.t_reached, 20.0);
  EXPECT_EQ(io::load_checkpoint(tmp / "split" / "checkpoint.h5").t, 20.0);

  out.start = io::StartMode::resume;
  const auto second = recording::run_recorded(run, out);
  ASSERT_TRUE(second.outcome.completed());
  EXPECT_EQ(second.record.resumed_from, 20.0);
  EXPECT_EQ(second.outcome.statistics.samples, whole.outcome.statistics.samples);
  EXPECT_NEAR(second.outcome.statistics.mean_gdot, whole.outcome.statistics.mean_gdot, 1e-6);
  EXPECT_NEAR(second.outcome.statistics.std_gdot, whole.outcome.statistics.std_gdot, 1e-6);
  EXPECT_GT(second.record.totals.steps, first.record.totals.steps) << "counters continue the checkpoint's";
  const auto rows = io::read_time_series(tmp / "split" / "time_series.csv");
  ASSERT_EQ(rows.size(), 31u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].t, static_cast<double>(i));

  // Resumed again, the finished run is reported from its files, which stay as they are.
  const auto series = slurp(tmp / "split" / "time_series.csv");
  const auto again = recording::run_recorded(run, out);
  EXPECT_TRUE(again.outcome.completed());
  EXPECT_EQ(again.outcome.statistics.samples, second.outcome.statistics.samples);
  EXPECT_DOUBLE_EQ(again.outcome.statistics.mean_gdot, second.outcome.statistics.mean_gdot);
  EXPECT_EQ(slurp(tmp / "split" / "time_series.csv"), series);

  // Another run's checkpoint is refused, every difference named.
  auto other = run;
  other.grid.points = 64;
  other.solver.rtol = 1e-8;
  try {
    (void)recording::run_recorded(other, out);
    ADD_FAILURE() << "resumed another run";
  } catch (const io::DifferentRunError& e) {
    EXPECT_NE(std::string(e.what()).find("points = 48 there, 64 here; rtol = 1e-09 there, 1e-08 here"),
              std::string::npos)
        << e.what();
  }
}

// A failing run (diverging: literal relaxation in a strong excursion) leaves its last good state
// in the checkpoint.
TEST(PdeRecording, FailedRunCheckpointsItsLastGoodState) {
  TempDir tmp("pde-failed");
  auto run = oscillating_run();
  run.solver.divergence_limit = 0.2;  // σ ≈ 0.15, γ̇ and w grow past 0.2 in the oscillation
  run.solver.rtol = 1e-6;
  run.solver.atol = 1e-9;
  recording::PdeOutputSettings out;
  out.directory = tmp / "run";
  const auto r = recording::run_recorded(run, out);
  ASSERT_EQ(r.outcome.status, pde::RunStatus::failed);
  EXPECT_EQ(r.outcome.failure, pde::FailureKind::diverged);
  ASSERT_TRUE(r.record.checkpoint);
  const auto c = io::load_checkpoint(*r.record.checkpoint);
  EXPECT_EQ(c.t, r.outcome.final_state.t);
  EXPECT_LT(c.t, r.outcome.t_reached);
  EXPECT_EQ(io::read_time_series(tmp / "run" / "time_series.csv").back().t, c.t);
}

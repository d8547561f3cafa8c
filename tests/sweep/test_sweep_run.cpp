// Sweeps into a file: threads give the rows of a serial run, bit for bit; a resume after a
// kill (rows lost mid-write, a torn line) ends with the same file as an uninterrupted run; a
// stopped sweep resumes; other settings are refused; job-array shares merge into the same file.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "rheochaos/io/row_log.hpp"
#include "rheochaos/sweep/row.hpp"
#include "rheochaos/sweep/scheduler.hpp"
#include "rheochaos/sweep/sweep_run.hpp"
#include "run_process.hpp"
#include "sweep_test_support.hpp"

namespace {

using namespace rheochaos;
using rheochaos::testing::slurp;

sweep::Output output_in(const std::filesystem::path& dir, bool resume = false) {
  sweep::Output out;
  out.directory = dir;
  out.resume = resume;
  return out;
}

// The reference: the whole tiny sweep on one thread, computed once.
const std::string& serial_file() {
  static const std::string text = [] {
    const auto dir = rheochaos::testing::temp_dir("sweep-serial");
    const auto summary = sweep::run_sweep(rheochaos::testing::tiny_sweep(), output_in(dir), 1);
    EXPECT_TRUE(summary.complete);
    EXPECT_EQ(summary.computed, 4u);
    return slurp(dir / "sweep.csv");
  }();
  return text;
}

// Keeps the header and the first `rows` rows of a file, then a torn half row.
void cut_after(const std::filesystem::path& file, int rows) {
  const auto text = slurp(file);
  std::size_t pos = text.find("\ntask,") + 1;
  for (int i = 0; i <= rows; ++i) pos = text.find('\n', pos) + 1;
  std::ofstream(file, std::ios::trunc) << text.substr(0, pos) << text.substr(pos, 20);
}

TEST(SweepRows, CellsRoundTripBitForBit) {
  const auto row = sweep::run_task(rheochaos::testing::tiny_sweep(), 3);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->status, "ok");
  EXPECT_EQ(row->phi, 0.8);
  EXPECT_EQ(row->sigma, 0.12);
  const auto back = sweep::from_cells(sweep::to_cells(*row));
  EXPECT_EQ(sweep::to_cells(back), sweep::to_cells(*row));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.lambda1), std::bit_cast<std::uint64_t>(row->lambda1));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.mean_gdot), std::bit_cast<std::uint64_t>(row->mean_gdot));
  EXPECT_EQ(sweep::to_cells(back).size(), sweep::row_columns().size());
}

// A point whose run throws is that point's failed row, and the sweep goes on (the catch in
// run_task): a fixed sample interval of 4 leaves 2–5 samples in the averaging window, and the
// classification refuses such a series with std::invalid_argument — how a 32 × 32 sweep died at
// φ = 0.8144 before the automatic interval was capped. A stopped run is no row.
TEST(SweepRows, AThrowingPointIsAFailedRowAndAStoppedOneNoRow) {
  auto settings = rheochaos::testing::tiny_sweep();
  settings.classification.sample_interval = 4;
  const auto row = sweep::run_task(settings, 1);
  ASSERT_TRUE(row.has_value());
  EXPECT_EQ(row->status, "failed");
  EXPECT_EQ(row->kind, "failed");
  EXPECT_NE(row->notes.find("too short to classify"), std::string::npos) << row->notes;
  EXPECT_TRUE(std::isnan(row->lambda1));
  EXPECT_TRUE(std::isnan(row->mean_gdot));
  EXPECT_EQ(row->phi, 0.8);
  EXPECT_EQ(row->sigma, 0.05);

  // An integration failure (a std::runtime_error: the step budget) is one too.
  auto budget = rheochaos::testing::tiny_sweep();
  budget.classification.lyapunov.integrator.max_steps = 2;
  const auto over = sweep::run_task(budget, 0);
  ASSERT_TRUE(over.has_value());
  EXPECT_EQ(over->status, "failed");

  const std::atomic<bool> stop{true};
  EXPECT_FALSE(sweep::run_task(settings, 1, &stop).has_value());

  // The sweep writes every point's failed row and completes.
  const auto dir = rheochaos::testing::temp_dir("sweep-failed-rows");
  const auto summary = sweep::run_sweep(settings, output_in(dir), 2);
  EXPECT_TRUE(summary.complete);
  EXPECT_EQ(summary.computed, 4u);
  EXPECT_EQ(summary.classes.at("failed"), 4u);
}

TEST(SweepRun, TwoThreadsWriteTheSerialFile) {
  const auto dir = rheochaos::testing::temp_dir("sweep-threads");
  const auto summary = sweep::run_sweep(rheochaos::testing::tiny_sweep(), output_in(dir), 2);
  EXPECT_EQ(summary.workers, 2);
  EXPECT_TRUE(summary.complete);
  EXPECT_EQ(slurp(dir / "sweep.csv"), serial_file());
}

TEST(SweepRun, AResumeAfterAKillComputesOnlyTheMissingRows) {
  const auto dir = rheochaos::testing::temp_dir("sweep-resume");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "sweep.csv") << serial_file();
  cut_after(dir / "sweep.csv", 2);
  EXPECT_THROW((void)sweep::run_sweep(rheochaos::testing::tiny_sweep(), output_in(dir), 1), std::invalid_argument)
      << "a fresh sweep never overwrites a file";
  std::size_t seen = 0;
  const auto summary = sweep::run_sweep(rheochaos::testing::tiny_sweep(), output_in(dir, true), 2,
                                        [&](const sweep::Row& row, std::size_t, std::size_t total) {
                                          EXPECT_GE(row.task, 2u);
                                          EXPECT_EQ(total, 4u);
                                          ++seen;
                                        });
  EXPECT_TRUE(summary.torn_line);
  EXPECT_EQ(summary.resumed, 2u);
  EXPECT_EQ(summary.computed, 2u);
  EXPECT_EQ(seen, 2u);
  EXPECT_EQ(slurp(dir / "sweep.csv"), serial_file());
  const auto again = sweep::run_sweep(rheochaos::testing::tiny_sweep(), output_in(dir, true), 2);
  EXPECT_EQ(again.computed, 0u) << "a complete file: nothing to do";
  EXPECT_EQ(slurp(dir / "sweep.csv"), serial_file());
}

TEST(SweepRun, AStoppedSweepKeepsItsRowsAndResumes) {
  const auto dir = rheochaos::testing::temp_dir("sweep-stop");
  std::atomic<bool> stop{false};
  const auto first = sweep::run_sweep(rheochaos::testing::tiny_sweep(), output_in(dir), 1,
                                      [&](const sweep::Row&, std::size_t, std::size_t) { stop = true; }, &stop);
  EXPECT_TRUE(first.stopped);
  EXPECT_FALSE(first.complete);
  EXPECT_GE(first.computed, 1u);
  EXPECT_LT(first.computed, 4u);
  const auto rest = sweep::run_sweep(rheochaos::testing::tiny_sweep(), output_in(dir, true), 1);
  EXPECT_EQ(rest.resumed + rest.computed, 4u);
  EXPECT_EQ(slurp(dir / "sweep.csv"), serial_file());
}

TEST(SweepRun, OtherSettingsAreRefusedByTheFingerprint) {
  const auto dir = rheochaos::testing::temp_dir("sweep-fingerprint");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "sweep.csv") << serial_file();
  auto other = rheochaos::testing::tiny_sweep();
  other.classification.lyapunov.max_time = 25;
  EXPECT_THROW((void)sweep::run_sweep(other, output_in(dir, true), 1), io::FingerprintMismatch);
  EXPECT_EQ(slurp(dir / "sweep.csv"), serial_file());
}

TEST(SweepRun, JobArraySharesMergeIntoTheSerialFile) {
  const auto dir = rheochaos::testing::temp_dir("sweep-array");
  const auto settings = rheochaos::testing::tiny_sweep();
  auto share = output_in(dir);
  share.task_count = 3;
  for (int i = 0; i < 3; ++i) {
    share.task_index = i;
    if (i == 2) {
      EXPECT_THROW((void)sweep::merge_task_files(settings, share), std::invalid_argument) << "a share missing";
    }
    const auto summary = sweep::run_sweep(settings, share, 1);
    EXPECT_EQ(summary.tasks, i == 0 ? 2u : 1u);  // tasks 0, 3 | 1 | 2
    EXPECT_TRUE(summary.complete);
  }
  const auto merged = sweep::merge_task_files(settings, share);
  EXPECT_TRUE(merged.complete);
  EXPECT_EQ(slurp(dir / "sweep.csv"), serial_file());
  share.task_index = 3;
  EXPECT_THROW(share.validate(), std::invalid_argument);
}

}  // namespace

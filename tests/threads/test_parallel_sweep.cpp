// A sweep on two threads — the scheduler's queue and its serialised sink — gives the rows of the
// same tasks run one after the other, bit for bit (run under ThreadSanitizer in CI).
#include <gtest/gtest.h>

#include <vector>

#include "rheochaos/sweep/scheduler.hpp"
#include "sweep_test_support.hpp"

namespace {

using namespace rheochaos;

struct CollectingSink final : sweep::RowSink {
  std::vector<std::vector<std::string>> rows;
  void row_done(const sweep::Row& row) override { rows.push_back(sweep::to_cells(row)); }
};

TEST(ParallelSweep, TwoThreadsGiveTheSerialRows) {
  auto settings = rheochaos::testing::tiny_sweep();
  settings.classification.lyapunov.min_time = 4;
  settings.classification.lyapunov.max_time = 8;
  const std::vector<std::size_t> tasks{0, 1, 2, 3};
  std::vector<std::vector<std::string>> serial;
  for (auto task : tasks) serial.push_back(sweep::to_cells(*sweep::run_task(settings, task)));
  CollectingSink sink;
  const auto result = sweep::run_tasks(settings, tasks, sink, 2);
  EXPECT_EQ(result.done, 4u);
  EXPECT_FALSE(result.stopped);
  ASSERT_EQ(sink.rows.size(), 4u);
  for (const auto& row : sink.rows) {
    const auto task = std::stoul(row.front());
    EXPECT_EQ(row, serial.at(task)) << "task " << task;
  }
}

}  // namespace

#pragma once
// Runs a sweep's tasks on std::thread workers with dynamic scheduling: the workers take the
// next task from one queue (an atomic counter over the task list) as they finish, since points
// cost very different amounts. Each task's run has its own state; the queue is the only shared
// mutable state, and the sink's calls, one per finished task, are serialised (a sink need not
// be thread-safe). A row's values do not depend on the thread that computed it or the order.
#include <atomic>
#include <cstddef>
#include <span>

#include "rheochaos/sweep/row.hpp"

namespace rheochaos::sweep {

// Receives every finished row, in completion order, one call at a time.
class RowSink {
 public:
  virtual ~RowSink() = default;
  virtual void row_done(const Row& row) = 0;
};

struct ScheduleResult {
  std::size_t done = 0;    // rows given to the sink
  bool stopped = false;    // the stop flag ended it before every task was done
};

// 0 threads: every core (std::thread::hardware_concurrency); never more than tasks. `stop` (may
// be null) ends the runs in progress at their next QR step; their tasks are not done. An
// exception from a run or the sink stops the other workers and is rethrown here.
[[nodiscard]] int worker_count(int threads, std::size_t tasks);
ScheduleResult run_tasks(const Settings& settings, std::span<const std::size_t> tasks, RowSink& sink,
                         int threads = 0, const std::atomic<bool>* stop = nullptr);

}  // namespace rheochaos::sweep

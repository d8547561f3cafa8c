#include "rheochaos/sweep/scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace rheochaos::sweep {

int worker_count(int threads, std::size_t tasks) {
  if (threads < 0) throw std::invalid_argument("threads = " + std::to_string(threads) + " (>= 0; 0: every core)");
  std::size_t n = threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
  n = std::min(n, std::max<std::size_t>(tasks, 1));
  return static_cast<int>(n);
}

ScheduleResult run_tasks(const Settings& settings, std::span<const std::size_t> tasks, RowSink& sink, int threads,
                         const std::atomic<bool>* stop) {
  const int workers = worker_count(threads, tasks.size());
  std::atomic<std::size_t> next{0};  // the queue
  std::atomic<bool> halt{false};     // the caller's stop, or a worker's exception
  std::atomic<int> running{workers};
  std::mutex sink_mutex;             // serialises the sink and the record of a failure
  std::exception_ptr failure;
  ScheduleResult result;

  const auto work = [&] {
    try {
      while (!halt.load()) {
        const std::size_t i = next.fetch_add(1);
        if (i >= tasks.size()) break;
        auto row = run_task(settings, tasks[i], &halt);
        if (!row) break;  // halted mid-run
        const std::lock_guard lock(sink_mutex);
        if (halt.load() && failure) break;
        sink.row_done(*row);
        ++result.done;
      }
    } catch (...) {
      const std::lock_guard lock(sink_mutex);
      if (!failure) failure = std::current_exception();
      halt = true;
    }
    --running;
  };

  // Even one worker runs on its own thread: this one polls the caller's stop flag.
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(workers));
  for (int w = 0; w < workers; ++w) pool.emplace_back(work);
  while (running.load() > 0) {
    if (stop != nullptr && stop->load()) halt = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  result.stopped = result.done < tasks.size();
  return result;
}

}  // namespace rheochaos::sweep

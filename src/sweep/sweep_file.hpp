#pragma once
// The parts of a sweep into a file that the serial/threaded driver and the MPI driver share.
#include <chrono>
#include <vector>

#include "rheochaos/io/row_log.hpp"
#include "rheochaos/sweep/scheduler.hpp"
#include "rheochaos/sweep/sweep_run.hpp"

namespace rheochaos::sweep::detail {

[[nodiscard]] io::RowLogHeader file_header(const Settings& settings, const Output& output);
// The tasks of this process's share (all, or every task_count-th).
[[nodiscard]] std::vector<std::size_t> share_tasks(const Settings& settings, const Output& output);

// Appends each row to the file and tells the observer.
class FileSink final : public RowSink {
 public:
  FileSink(io::RowLog& log, std::size_t total, const RowObserver& observer) : log_(log), total_(total), observer_(observer) {}
  void row_done(const Row& row) override;
  void row_done_cells(const std::vector<std::string>& cells);  // a row received as text
  [[nodiscard]] std::size_t computed() const { return computed_; }

 private:
  io::RowLog& log_;
  std::size_t total_;
  const RowObserver& observer_;
  std::size_t computed_ = 0;
};

// Opens (or resumes) the file of `output` after validating both; creates the directory.
[[nodiscard]] io::RowLog open_file(const Settings& settings, const Output& output);
// The tasks of the share that the file does not hold yet.
[[nodiscard]] std::vector<std::size_t> pending_tasks(const io::RowLog& log, const std::vector<std::size_t>& share);
// Sorts the file if it is complete and fills in the summary's file fields.
void finish(io::RowLog& log, std::size_t share_size, Summary& summary);

using Clock = std::chrono::steady_clock;
[[nodiscard]] inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace rheochaos::sweep::detail

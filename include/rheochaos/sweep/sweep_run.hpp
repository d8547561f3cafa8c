#pragma once
// A sweep into a directory: DIR/sweep.csv (io::RowLog) gets each row as it finishes; a
// resume reads the rows already there back and runs only the others (no task lost or done
// twice; a torn last line is discarded; a file of other settings is refused by its
// fingerprint); once every task is in the file it is rewritten sorted by task number, so the
// file is the same whatever the scheduling — threads, MPI ranks (mpi.hpp) or a resume.
//
// Job arrays without MPI: task_count processes, each with its own task_index, do the tasks
// index ≡ task_index (mod task_count), each into DIR/sweep.task-<index>-of-<count>.csv (the
// same resume rules); merge_task_files then joins them into DIR/sweep.csv.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "rheochaos/sweep/row.hpp"

namespace rheochaos::sweep {

struct Output {
  std::filesystem::path directory;  // created if needed
  bool resume = false;              // else an existing file is refused
  int task_index = 0, task_count = 1;
  void validate() const;            // 0 ≤ task_index < task_count
  // sweep.csv, or sweep.task-<index>-of-<count>.csv with task_count > 1.
  [[nodiscard]] std::filesystem::path file() const;
};

// Called after each row is written (from one thread at a time): the row, rows in the file, all
// rows this process's file will hold.
using RowObserver = std::function<void(const Row& row, std::size_t rows_written, std::size_t rows_total)>;

struct Summary {
  std::filesystem::path file;
  std::string fingerprint;
  std::size_t tasks = 0;         // in this file (all, or this job-array task's share)
  std::size_t resumed = 0;       // read back from an earlier run
  std::size_t computed = 0;      // done now
  bool torn_line = false;        // a torn last line was discarded
  bool complete = false;         // every task is in the file (then sorted)
  bool stopped = false;
  int workers = 0;               // threads (or MPI ranks)
  int ranks = 1;
  double seconds = 0.0;          // wall time of this process's work
  std::map<std::string, std::size_t> classes;  // rows per class, over the whole file
  // Nonzero on an MPI worker rank, which writes and prints nothing: the exit code it should end with.
  int worker_exit_code = -1;
  [[nodiscard]] bool is_worker() const { return worker_exit_code >= 0; }
};

// Validates both (std::invalid_argument, before anything is written), then runs.
Summary run_sweep(const Settings& settings, const Output& output, int threads = 0, const RowObserver& observer = {},
                  const std::atomic<bool>* stop = nullptr);

// Joins the complete task files of a job array (task_count of them in output.directory) into
// output.directory/sweep.csv, sorted; std::invalid_argument if one is missing, incomplete or of
// other settings.
Summary merge_task_files(const Settings& settings, const Output& output);

}  // namespace rheochaos::sweep

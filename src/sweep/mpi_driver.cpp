// The MPI driver (mpi.hpp): rank 0 hands out tasks one at a time, computes on a second thread
// and writes the file; the other ranks compute.
#include <chrono>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "mpi_session.hpp"
#include "rheochaos/io/row_log.hpp"
#include "rheochaos/sweep/mpi.hpp"
#include "sweep_file.hpp"

namespace rheochaos::sweep {
namespace {

using detail::MpiSession;
constexpr const char* no_task = "-";

// Phase 1, on every rank alike (no messages): the settings and the rank count.
void check_everywhere(const Settings& settings, const Output& output, int ranks) {
  settings.validate();
  output.validate();
  if (output.task_count > 1) throw std::invalid_argument("--task-index/--task-count and MPI are alternatives: use one");
  if (static_cast<std::size_t>(ranks) > settings.grid.tasks()) {
    throw std::invalid_argument(std::to_string(ranks) + " MPI ranks for " + std::to_string(settings.grid.tasks()) +
                                " sweep tasks: use at most one rank per task");
  }
}

Summary work(const MpiSession& mpi, const Settings& settings, const std::atomic<bool>* stop) {
  Summary summary;
  summary.ranks = mpi.size();
  mpi.send(0, MpiSession::request, "");
  while (true) {
    const auto message = mpi.receive(0);
    if (message.text == no_task) break;
    const auto task = static_cast<std::size_t>(std::stoull(message.text));
    std::optional<Row> row;
    try {
      row = run_task(settings, task, stop);
    } catch (const std::exception& e) {
      mpi.send(0, MpiSession::error, "rank " + std::to_string(mpi.rank()) + ", task " + std::to_string(task) + ": " + e.what());
      continue;  // rank 0 answers with no_task
    }
    if (!row) {
      mpi.send(0, MpiSession::stopped, "");
      summary.stopped = true;
      continue;
    }
    std::string text;
    for (const auto& cell : to_cells(*row)) text += (text.empty() ? "" : ",") + cell;
    mpi.send(0, MpiSession::row, text);
    ++summary.computed;
  }
  summary.worker_exit_code = summary.stopped ? 130 : 0;
  return summary;
}

Summary coordinate(const MpiSession& mpi, io::RowLog& log, const Settings& settings, const Output& output,
                   const RowObserver& observer, const std::atomic<bool>* stop) {
  const auto t0 = detail::Clock::now();
  const auto share = detail::share_tasks(settings, output);
  const auto pending = detail::pending_tasks(log, share);
  detail::FileSink sink(log, share.size(), observer);
  std::mutex mutex;  // the queue position, the sink, the first failure
  std::size_t next = 0;
  std::exception_ptr failure;
  std::atomic<bool> halt{false};
  const auto take = [&]() -> std::optional<std::size_t> {
    const std::lock_guard lock(mutex);
    if (halt.load() || next >= pending.size()) return std::nullopt;
    return pending[next++];
  };
  const auto fail = [&](std::exception_ptr e) {
    const std::lock_guard lock(mutex);
    if (!failure) failure = e;
    halt = true;
  };
  bool local_stopped = false;
  std::thread local([&] {
    try {
      while (const auto task = take()) {
        const auto row = run_task(settings, *task, &halt);
        if (!row) {
          local_stopped = true;
          break;
        }
        const std::lock_guard lock(mutex);
        sink.row_done(*row);
      }
    } catch (...) {
      fail(std::current_exception());
    }
  });

  int active = mpi.size() - 1;
  bool remote_stopped = false;
  while (active > 0) {
    if (stop != nullptr && stop->load()) halt = true;
    std::optional<MpiSession::Message> message;
    try {
      message = mpi.poll();
    } catch (...) {
      fail(std::current_exception());
      break;  // MPI itself is broken: no one can be told
    }
    if (!message) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    if (message->tag == MpiSession::row) {
      try {
        const std::lock_guard lock(mutex);
        if (!failure) sink.row_done_cells(io::split_cells(message->text));
      } catch (...) {
        fail(std::current_exception());
      }
    } else if (message->tag == MpiSession::error) {
      fail(std::make_exception_ptr(std::runtime_error(message->text)));
    }
    std::optional<std::size_t> task;
    if (message->tag == MpiSession::stopped) {
      remote_stopped = true;
    } else {
      task = take();
    }
    mpi.send(message->source, MpiSession::task, task ? std::to_string(*task) : std::string(no_task));
    if (!task) --active;
  }
  local.join();
  if (failure) std::rethrow_exception(failure);

  Summary summary;
  summary.fingerprint = settings.fingerprint();
  summary.ranks = mpi.size();
  summary.workers = mpi.size();
  summary.computed = sink.computed();
  summary.stopped = local_stopped || remote_stopped || log.rows().size() < share.size();
  detail::finish(log, share.size(), summary);
  summary.seconds = detail::seconds_since(t0);
  return summary;
}

}  // namespace

bool mpi_available() { return true; }

Summary run_sweep_mpi(const Settings& settings, const Output& output, const RowObserver& observer,
                      const std::atomic<bool>* stop) {
  const MpiSession mpi;
  try {
    check_everywhere(settings, output, mpi.size());
  } catch (const std::invalid_argument&) {
    if (mpi.rank() == 0) throw;
    // Rank 0 says what is wrong, and its exit code is mpirun's. The others end quietly with 0:
    // a non-zero exit here would make mpirun print its banner into the middle of rank 0's line.
    Summary quiet;
    quiet.worker_exit_code = 0;
    return quiet;
  }
  // Phase 2: rank 0 opens (or resumes) the file and tells the others whether to go on.
  std::optional<io::RowLog> log;
  std::exception_ptr refused;
  if (mpi.rank() == 0) {
    try {
      std::filesystem::create_directories(output.directory);
      log.emplace(output.file(), detail::file_header(settings, output),
                  output.resume ? io::RowLog::Open::resume : io::RowLog::Open::create);
    } catch (...) {
      refused = std::current_exception();
    }
  }
  const std::string go = mpi.broadcast(refused ? "refused" : "go");
  if (go != "go") {
    if (refused) std::rethrow_exception(refused);
    Summary quiet;  // as above
    quiet.worker_exit_code = 0;
    return quiet;
  }
  if (mpi.rank() != 0) return work(mpi, settings, stop);
  return coordinate(mpi, *log, settings, output, observer, stop);
}

}  // namespace rheochaos::sweep

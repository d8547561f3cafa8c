#include "rheochaos/sweep/sweep_run.hpp"

#include <algorithm>
#include <stdexcept>

#include "rheochaos/version.hpp"
#include "sweep_file.hpp"

namespace rheochaos::sweep {

void Output::validate() const {
  if (directory.empty()) throw std::invalid_argument("a sweep needs an output directory (--output DIR)");
  if (task_count < 1) throw std::invalid_argument("task count " + std::to_string(task_count) + " (>= 1)");
  if (task_index < 0 || task_index >= task_count) {
    throw std::invalid_argument("task index " + std::to_string(task_index) + " is outside 0 .. " +
                                std::to_string(task_count - 1));
  }
}

std::filesystem::path Output::file() const {
  if (task_count == 1) return directory / "sweep.csv";
  return directory / ("sweep.task-" + std::to_string(task_index) + "-of-" + std::to_string(task_count) + ".csv");
}

namespace detail {

io::RowLogHeader file_header(const Settings& settings, const Output& output) {
  io::RowLogHeader h;
  h.format = "rheochaos-sweep 1";
  h.fingerprint = settings.fingerprint();
  h.columns = row_columns();
  h.metadata = {{"grid", settings.grid.text()},
                {"tasks", std::to_string(settings.grid.tasks())},
                {"share", std::to_string(output.task_index) + " of " + std::to_string(output.task_count)},
                {"settings", settings.description()},
                {"rheochaos_version", build_info::version},
                {"git", build_info::git_describe}};
  return h;
}

std::vector<std::size_t> share_tasks(const Settings& settings, const Output& output) {
  std::vector<std::size_t> tasks;
  for (std::size_t i = static_cast<std::size_t>(output.task_index); i < settings.grid.tasks();
       i += static_cast<std::size_t>(output.task_count)) {
    tasks.push_back(i);
  }
  return tasks;
}

void FileSink::row_done(const Row& row) { row_done_cells(to_cells(row)); }

void FileSink::row_done_cells(const std::vector<std::string>& cells) {
  log_.append(cells);
  ++computed_;
  if (observer_) observer_(from_cells(cells), log_.rows().size(), total_);
}

io::RowLog open_file(const Settings& settings, const Output& output) {
  settings.validate();
  output.validate();
  std::filesystem::create_directories(output.directory);
  return io::RowLog(output.file(), file_header(settings, output),
                    output.resume ? io::RowLog::Open::resume : io::RowLog::Open::create);
}

std::vector<std::size_t> pending_tasks(const io::RowLog& log, const std::vector<std::size_t>& share) {
  std::vector<std::size_t> pending;
  for (auto task : share) {
    if (!log.contains(task)) pending.push_back(task);
  }
  return pending;
}

void finish(io::RowLog& log, std::size_t share_size, Summary& summary) {
  summary.file = log.path();
  summary.tasks = share_size;
  summary.resumed = log.resumed_rows();
  summary.torn_line = log.discarded_torn_line();
  summary.complete = log.rows().size() == share_size;
  if (summary.complete) log.finalise();
  const auto class_column = static_cast<std::size_t>(
      std::find(row_columns().begin(), row_columns().end(), "class") - row_columns().begin());
  for (const auto& [key, cells] : log.rows()) ++summary.classes[cells[class_column]];
}

}  // namespace detail

Summary run_sweep(const Settings& settings, const Output& output, int threads, const RowObserver& observer,
                  const std::atomic<bool>* stop) {
  const auto t0 = detail::Clock::now();
  (void)worker_count(threads, 1);  // a bad count is refused before the file is touched
  auto log = detail::open_file(settings, output);
  const auto share = detail::share_tasks(settings, output);
  const auto pending = detail::pending_tasks(log, share);
  detail::FileSink sink(log, share.size(), observer);
  Summary summary;
  summary.fingerprint = settings.fingerprint();
  summary.workers = worker_count(threads, pending.size());
  const auto result = run_tasks(settings, pending, sink, threads, stop);
  summary.computed = result.done;
  summary.stopped = result.stopped;
  detail::finish(log, share.size(), summary);
  summary.seconds = detail::seconds_since(t0);
  return summary;
}

Summary merge_task_files(const Settings& settings, const Output& output) {
  const auto t0 = detail::Clock::now();
  settings.validate();
  output.validate();
  Output merged = output;
  merged.task_index = 0;
  merged.task_count = 1;
  merged.resume = false;
  std::vector<std::unique_ptr<io::RowLog>> parts;
  for (int i = 0; i < output.task_count; ++i) {
    Output part = output;
    part.task_index = i;
    part.resume = true;
    if (!std::filesystem::exists(part.file())) {
      throw std::invalid_argument("job-array task file " + part.file().string() + " is missing");
    }
    parts.push_back(std::make_unique<io::RowLog>(part.file(), detail::file_header(settings, part), io::RowLog::Open::resume));
    const auto share = detail::share_tasks(settings, part);
    if (parts.back()->rows().size() != share.size()) {
      throw std::invalid_argument("job-array task file " + part.file().string() + " holds " +
                                  std::to_string(parts.back()->rows().size()) + " of its " +
                                  std::to_string(share.size()) + " rows: resume that task first");
    }
  }
  auto log = detail::open_file(settings, merged);
  for (const auto& part : parts) {
    for (const auto& [key, cells] : part->rows()) log.append(cells);
  }
  Summary summary;
  summary.fingerprint = settings.fingerprint();
  summary.computed = 0;
  detail::finish(log, settings.grid.tasks(), summary);
  summary.resumed = summary.tasks;
  summary.seconds = detail::seconds_since(t0);
  return summary;
}

}  // namespace rheochaos::sweep

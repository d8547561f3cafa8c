#pragma once
// The output directory of a run and the rules for starting or resuming in it, shared by the
// model's and the DEM's runs:
//   fresh   refuses a directory that already holds a run (any of its run files), so nothing is
//           overwritten by accident;
//   force   starts over there, removing the earlier run's files when the run starts (create());
//   resume  loads DIR/checkpoint.h5 and requires that it belongs to this run: the parameters
//           that fix the trajectory must be equal — every difference is listed in one line —
//           and the files the run continues must be there.
// Nothing is created or modified before create(): a refused start leaves the directory as it was.
// (Truncating the files past the checkpoint is the writers' own resume, e.g.
// TimeSeriesWriter::resume, Hdf5FieldWriter::reopen.)
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/csv_writer.hpp"

namespace rheochaos::io {

enum class StartMode { fresh, force, resume };

// A checkpoint of another run: its parameters differ from this run's (the message lists them).
class DifferentRunError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Every parameter that differs between a stored set and this run's, in name order, e.g.
// {"sigma = 0.15 there, 0.16 here", "points = 48 there, 64 here", "rate: none there, 0.1 here"}.
[[nodiscard]] std::vector<std::string> parameter_differences(const Metadata& there, const Metadata& here);

class RunDirectory {
 public:
  // directory empty: a run that writes nothing (fresh or force only). run_files: the names of
  // the files this kind of run writes (what "holds a run" means, and what force removes).
  // required_on_resume: those a resume continues (each must exist). Throws
  // std::invalid_argument (DifferentRunError for other parameters), one line naming the file
  // or the differences, if the start is refused. check_layout (optional) runs on the loaded
  // checkpoint before its parameters are compared, so a file of another layout is refused for
  // that reason (it throws std::invalid_argument). Creates nothing.
  RunDirectory(std::filesystem::path directory, StartMode mode, Metadata parameters,
               std::vector<std::string> run_files, const std::vector<std::string>& required_on_resume = {},
               const std::function<void(const Checkpoint&)>& check_layout = {});

  [[nodiscard]] bool enabled() const { return !directory_.empty(); }
  [[nodiscard]] StartMode mode() const { return mode_; }
  [[nodiscard]] const std::filesystem::path& directory() const { return directory_; }
  [[nodiscard]] std::filesystem::path file(std::string_view name) const { return directory_ / name; }
  [[nodiscard]] std::filesystem::path checkpoint_path() const { return file("checkpoint.h5"); }
  [[nodiscard]] const Metadata& parameters() const { return parameters_; }
  // The checkpoint (resume only).
  [[nodiscard]] const std::optional<Checkpoint>& checkpoint() const { return checkpoint_; }

  // Creates the directory (std::runtime_error naming it if impossible); force removes the files
  // of the earlier run. Call once the run starts.
  void create() const;
  // Atomically writes `c` as DIR/checkpoint.h5 with this run's parameters.
  void save_checkpoint(Checkpoint c) const;

 private:
  std::filesystem::path directory_;
  StartMode mode_;
  Metadata parameters_;
  std::vector<std::string> run_files_;
  std::optional<Checkpoint> checkpoint_;
};

}  // namespace rheochaos::io

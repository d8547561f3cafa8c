#pragma once
// Files of a model (PDE) run in one output directory (formats: notes/io-formats.md), written by
// an observer of pde::run and resumed from its checkpoint:
//
//   time_series.csv   one row per output time (io::TimeSeriesWriter)
//   fields.h5         σ, w, γ̇ on the grid at every field_every-th output (io::Hdf5FieldWriter)
//   checkpoint.h5     the latest complete state: at the first output, then every
//                     checkpoint_interval wall-clock seconds, and where the run ends
//
// Usage (run_recorded in pde_recorded_run.hpp does this):
//   recording::PdeRecorder recorder(run, output);   // with StartMode::resume: loads the checkpoint
//   run.resume = recorder.resume();                 // state and stored series
//   auto outcome = pde::run(run, {&recorder}, &stop);
//   auto record = recorder.finish(outcome);         // saves the final (or last good) state
//
// Resume: the checkpoint's parameters (run_parameters: everything that fixes the trajectory,
// not t_end) and state description must be this run's; the time series keeps its rows up to the
// checkpoint's time (they are the run's earlier output series, so its statistics are those of
// the whole run), fields.h5 its rows up to that time (a missing one starts afresh there, with a
// warning); the run then appends what the uninterrupted run would have written. Solver counters
// continue the checkpoint's. Nothing is created before the run starts (on_start).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/io/attributes.hpp"
#include "rheochaos/io/csv_writer.hpp"
#include "rheochaos/io/run_directory.hpp"
#include "rheochaos/pde/run.hpp"

namespace rheochaos::recording {

struct PdeOutputSettings {
  std::filesystem::path directory;    // empty: nothing is written (and nothing can be resumed)
  io::StartMode start = io::StartMode::fresh;
  int field_every = 1;                // every k-th output row (and the last) to fields.h5; 0: none
  double checkpoint_interval = 60.0;  // wall-clock seconds between checkpoints, > 0
  io::Metadata metadata;              // extra lines for the files, e.g. {"command", "integrate"}
  io::Attributes checkpoint_extras;   // stored in the checkpoint's run group (e.g. the CLI's options)

  void validate() const;  // std::invalid_argument naming the value
};

// The parameters that identify a run (fingerprinted in its checkpoint, attributes of its files):
// φ, σ₀ (the drive), Γ, b, c, the a(φ) law, negative_stress, relaxation, L, points, scheme, bc,
// integrator, rtol, atol, max_step, t_start, output_interval, the initial condition and its
// perturbation, plate_mass (plate), rate (rate). Not t_end: a resume may extend the run.
[[nodiscard]] io::Metadata run_parameters(const pde::Run& run);

// Solver counters of the whole run (across resumes).
struct RunCounters {
  std::int64_t steps = 0, rhs_evals = 0, jac_evals = 0;
};

// What the recorder adds to an outcome.
struct PdeRecord {
  std::optional<double> resumed_from;          // the checkpoint's time
  RunCounters totals;                          // counters of the whole run
  std::optional<std::filesystem::path> checkpoint;  // written at the end (failed: the last good state)
  std::string parameter_fingerprint;
  std::vector<std::string> warnings;           // one line each (e.g. a missing field file restarted)
};

class PdeRecorder final : public pde::Observer {
 public:
  // Validates the output settings and, with StartMode::resume, loads and checks the checkpoint
  // and the stored time series (std::invalid_argument naming why it cannot be resumed;
  // io::DifferentRunError listing every parameter that differs). Creates nothing.
  PdeRecorder(const pde::Run& run, PdeOutputSettings output);
  ~PdeRecorder() override;
  PdeRecorder(const PdeRecorder&) = delete;
  PdeRecorder& operator=(const PdeRecorder&) = delete;

  // Where to continue (StartMode::resume), for Run::resume: the checkpointed state and the
  // stored output series up to it.
  [[nodiscard]] const std::optional<pde::Resume>& resume() const;
  [[nodiscard]] bool writes_files() const;
  [[nodiscard]] std::filesystem::path checkpoint_path() const;
  [[nodiscard]] const io::Metadata& parameters() const;
  // Counters of the run before this process (the checkpoint's), zero for a fresh start.
  [[nodiscard]] RunCounters earlier_counters() const;

  // Creates the directory and the files, or reopens them on resume (a damaged field file:
  // std::invalid_argument before the time series is touched).
  void on_start(const pde::RunInfo& info) override;
  void on_output(const pde::Snapshot& snapshot) override;
  // Saves the state the run ended in (completed, stopped) or its last good state (failed, if
  // later than the last checkpoint), records t_reached in fields.h5 and closes the files.
  [[nodiscard]] PdeRecord finish(const pde::RunOutcome& outcome);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rheochaos::recording

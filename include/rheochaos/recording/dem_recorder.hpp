#pragma once
// Files of a DEM run in one output directory (formats: notes/io-formats.md, "DEM runs"), written
// by an observer of the run and resumed from its checkpoint:
//
//   time_series.csv  one row per sample (dem_time_series.hpp)           single runs
//   fields.h5        y-profiles at the field times                      single runs with fields
//   stress_maps.h5   map_cells × map_cells maps at the field times      with map_cells > 0
//   flowcurve.csv    one row per completed point (flow_curve_file.hpp)  flow curves
//   checkpoint.h5    the latest state (dem_checkpoint_file.hpp)         every run
//
// Usage (the CLI's `dem` commands do this):
//   recording::DemRecorder recorder(run, output);      // with output.resume: loads the checkpoint
//   run.resume = recorder.resume_state();
//   auto outcome = dem::run_shear(run, {&recorder}, &stop);
//   auto summary = recorder.finish(outcome);           // saves the final (or stopped) state
//
// Resume: the checkpoint's parameters (run_parameters below: everything that fixes the
// trajectory and the files' layout, not the run's length) must equal this run's; the time series
// keeps its rows up to the checkpoint's time, fields.h5 and stress_maps.h5 their rows up to its
// clock; the run then appends exactly what the uninterrupted run would have written.
// Nothing is created before the run starts (on_start), so bad settings leave no directory.
#include <filesystem>
#include <memory>
#include <optional>

#include "rheochaos/dem/observer.hpp"
#include "rheochaos/dem/protocol_runs.hpp"
#include "rheochaos/io/attributes.hpp"
#include "rheochaos/io/csv_writer.hpp"
#include "rheochaos/recording/dem_summary.hpp"

namespace rheochaos::recording {

struct DemOutputSettings {
  std::filesystem::path directory;  // empty: nothing is written (and nothing can be resumed)
  bool resume = false;              // continue from directory/checkpoint.h5
  int field_bins = 16;              // bins of the y-profiles (when the run reports fields)
  int map_cells = 0;                // > 0: also map_cells × map_cells maps (needs fields)
  io::Metadata metadata;            // extra description for every file, e.g. {"command", "dem shear"}
  bool force = false;               // start over in a directory that holds a run (io::RunDirectory)

  void validate() const;  // std::invalid_argument naming the value
};

// The parameters that fix a run's trajectory and its files (compared on resume; the length of
// the run — strain, t_end — and its error-bar blocks are not among them for single runs, so a
// resume may extend a run).
[[nodiscard]] io::Metadata run_parameters(const dem::Run<dem::ShearProtocol>& run, const DemOutputSettings& output);
[[nodiscard]] io::Metadata run_parameters(const dem::Run<dem::WallsProtocol>& run, const DemOutputSettings& output);
[[nodiscard]] io::Metadata run_parameters(const dem::Run<dem::FeedbackProtocol>& run, const DemOutputSettings& output);
[[nodiscard]] io::Metadata run_parameters(const dem::Run<dem::RateScan>& run, const DemOutputSettings& output);
[[nodiscard]] io::Metadata run_parameters(const dem::Run<dem::StressScan>& run, const DemOutputSettings& output);

class DemRecorder final : public dem::Observer {
 public:
  // Validates the output settings against the run (fields need a directory, maps need fields,
  // resume needs a directory), refuses a directory that already holds a run unless force or
  // resume, and with resume loads the checkpoint (io::RunDirectory: std::invalid_argument naming
  // why it cannot be resumed, every differing parameter listed). Creates nothing.
  DemRecorder(const dem::Run<dem::ShearProtocol>& run, DemOutputSettings output);
  DemRecorder(const dem::Run<dem::WallsProtocol>& run, DemOutputSettings output);
  DemRecorder(const dem::Run<dem::FeedbackProtocol>& run, DemOutputSettings output);
  DemRecorder(const dem::Run<dem::RateScan>& run, DemOutputSettings output);
  DemRecorder(const dem::Run<dem::StressScan>& run, DemOutputSettings output);
  ~DemRecorder() override;
  DemRecorder(const DemRecorder&) = delete;
  DemRecorder& operator=(const DemRecorder&) = delete;

  // The state to resume from (set with DemOutputSettings::resume), for Run::resume.
  [[nodiscard]] const std::optional<dem::RunState>& resume_state() const;
  [[nodiscard]] bool writes_files() const;
  [[nodiscard]] std::filesystem::path checkpoint_path() const;
  [[nodiscard]] const io::Metadata& parameters() const;

  // Creates the directory and the files, or reopens them on resume.
  void on_start(const dem::Simulation& sim, bool resumed) override;
  void on_sample(const dem::Simulation& sim, const dem::Sample& sample) override;
  void on_fields(const dem::Simulation& sim, double clock) override;
  void on_checkpoint(const dem::RunState& state) override;
  // Saves the state the run ended in (completed: a resume with a longer run extends it;
  // stopped: it continues) and, for flow curves, flowcurve.csv with the completed points;
  // returns the run's summary.
  [[nodiscard]] DemSummary finish(const dem::RunOutcome& outcome);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rheochaos::recording

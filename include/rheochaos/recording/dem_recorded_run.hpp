#pragma once
// A DEM protocol with its files, as one call: a DemRecorder (dem_recorder.hpp) around
// dem::run_shear / run_walls / run_feedback / run_rate_scan / run_stress_scan — resume from the
// directory's checkpoint if asked, the run with the recorder first and then `observers`, the final
// (or stopped) state saved — and the run's summary.
//
//   recording::DemOutputSettings out;  out.directory = "out";  // out.resume = true to continue
//   auto r = recording::run_recorded(run, out, {&progress}, &stop_flag);
//   if (r.outcome.status == dem::RunStatus::stopped) … r.summary.stopped_at, r.checkpoint …
#include <atomic>
#include <filesystem>
#include <optional>

#include "rheochaos/recording/dem_recorder.hpp"

namespace rheochaos::recording {

struct DemRecordedRun {
  dem::RunOutcome outcome;
  DemSummary summary;
  std::optional<std::filesystem::path> checkpoint;  // the checkpoint written (with an output directory)
};

// Bad settings, a resume of another run or beyond the run's end: std::invalid_argument before
// anything is written.
[[nodiscard]] DemRecordedRun run_recorded(const dem::Run<dem::ShearProtocol>& run, const DemOutputSettings& output,
                                          const dem::Observers& observers = {},
                                          const std::atomic<bool>* stop = nullptr);
[[nodiscard]] DemRecordedRun run_recorded(const dem::Run<dem::WallsProtocol>& run, const DemOutputSettings& output,
                                          const dem::Observers& observers = {},
                                          const std::atomic<bool>* stop = nullptr);
[[nodiscard]] DemRecordedRun run_recorded(const dem::Run<dem::FeedbackProtocol>& run, const DemOutputSettings& output,
                                          const dem::Observers& observers = {},
                                          const std::atomic<bool>* stop = nullptr);
[[nodiscard]] DemRecordedRun run_recorded(const dem::Run<dem::RateScan>& run, const DemOutputSettings& output,
                                          const dem::Observers& observers = {},
                                          const std::atomic<bool>* stop = nullptr);
[[nodiscard]] DemRecordedRun run_recorded(const dem::Run<dem::StressScan>& run, const DemOutputSettings& output,
                                          const dem::Observers& observers = {},
                                          const std::atomic<bool>* stop = nullptr);

}  // namespace rheochaos::recording

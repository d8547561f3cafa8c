#include "rheochaos/recording/dem_recorded_run.hpp"

namespace rheochaos::recording {
namespace {

template <class P, class RunFn>
DemRecordedRun record(dem::Run<P> run, const DemOutputSettings& output, const dem::Observers& observers,
                      const std::atomic<bool>* stop, RunFn run_fn) {
  DemRecorder recorder(run, output);
  run.resume = recorder.resume_state();
  dem::Observers all{&recorder};
  all.insert(all.end(), observers.begin(), observers.end());
  DemRecordedRun r;
  r.outcome = run_fn(run, all, stop);
  r.summary = recorder.finish(r.outcome);
  if (recorder.writes_files()) r.checkpoint = recorder.checkpoint_path();
  return r;
}

}  // namespace

DemRecordedRun run_recorded(const dem::Run<dem::ShearProtocol>& run, const DemOutputSettings& output,
                            const dem::Observers& observers, const std::atomic<bool>* stop) {
  return record(run, output, observers, stop, dem::run_shear);
}

DemRecordedRun run_recorded(const dem::Run<dem::WallsProtocol>& run, const DemOutputSettings& output,
                            const dem::Observers& observers, const std::atomic<bool>* stop) {
  return record(run, output, observers, stop, dem::run_walls);
}

DemRecordedRun run_recorded(const dem::Run<dem::FeedbackProtocol>& run, const DemOutputSettings& output,
                            const dem::Observers& observers, const std::atomic<bool>* stop) {
  return record(run, output, observers, stop, dem::run_feedback);
}

DemRecordedRun run_recorded(const dem::Run<dem::RateScan>& run, const DemOutputSettings& output,
                            const dem::Observers& observers, const std::atomic<bool>* stop) {
  return record(run, output, observers, stop, dem::run_rate_scan);
}

DemRecordedRun run_recorded(const dem::Run<dem::StressScan>& run, const DemOutputSettings& output,
                            const dem::Observers& observers, const std::atomic<bool>* stop) {
  return record(run, output, observers, stop, dem::run_stress_scan);
}

}  // namespace rheochaos::recording

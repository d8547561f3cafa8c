#include "rheochaos/recording/pde_recorded_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"

namespace rheochaos::recording {

RecordedRun run_recorded(pde::Run run, const PdeOutputSettings& output, const pde::Observers& observers,
                         const std::atomic<bool>* stop) {
  run.validate();
  (void)pde::initial_state(run, pde::make_system(run));  // e.g. a flowing start where no flow exists
  PdeRecorder recorder(run, output);
  RecordedRun result;
  if (const auto& resume = recorder.resume()) {
    const double t = resume->state.t;
    const double t_end = run.output.t_end;
    if (t > t_end + 1e-12 * std::max(1.0, std::fabs(t_end))) {
      throw std::invalid_argument("cannot resume: the run in '" + output.directory.string() + "' already reached t = " +
                                  base::format_value(t) + ", after t_end = " + base::format_value(run.output.t_end) +
                                  " (a resume can only extend a run)");
    }
    if (run.output.is_end(t)) {  // finished: report it from its files, touch nothing
      auto& o = result.outcome;
      o.status = pde::RunStatus::completed;
      o.t_reached = t;
      o.final_state = resume->state;
      o.samples = resume->earlier;
      o.statistics = pde::run_statistics(o.samples, run.output);
      result.record.resumed_from = t;
      result.record.totals = recorder.earlier_counters();
      result.record.checkpoint = recorder.checkpoint_path();
      result.record.parameter_fingerprint = io::parameter_fingerprint(recorder.parameters());
      return result;
    }
    run.resume = resume;
  }
  pde::Observers all{&recorder};
  all.insert(all.end(), observers.begin(), observers.end());
  result.outcome = pde::run(run, all, stop);
  result.record = recorder.finish(result.outcome);
  return result;
}

}  // namespace rheochaos::recording

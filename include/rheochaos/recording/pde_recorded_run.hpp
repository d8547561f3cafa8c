#pragma once
// A model run with its files, as one call: the PdeRecorder (pde_recorder.hpp) around pde::run,
// with the resume rules — continue from the checkpoint with the stored series, refuse a t_end
// before the time the run already reached, and report an already finished run without touching
// its files.
#include <atomic>

#include "rheochaos/pde/run.hpp"
#include "rheochaos/recording/pde_recorder.hpp"

namespace rheochaos::recording {

struct RecordedRun {
  pde::RunOutcome outcome;  // statistics and samples of the whole run (the stored part included)
  PdeRecord record;
};

// Validates `run` and the output settings before anything is written (std::invalid_argument);
// on resume, a checkpoint after run.output.t_end is refused (naming both times) and one at
// t_end gives a completed outcome from the stored files. `observers` are called after the
// recorder. Exceptions of observers propagate; a failed integration is outcome.status.
[[nodiscard]] RecordedRun run_recorded(pde::Run run, const PdeOutputSettings& output,
                                       const pde::Observers& observers = {}, const std::atomic<bool>* stop = nullptr);

}  // namespace rheochaos::recording

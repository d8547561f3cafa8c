#pragma once
// One row of a sweep: a task's parameters and its classified run, and the row's text form (the
// sweep file's cells; numbers in their shortest round-tripping form, so a row read back is
// bit-identical to the row computed).
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "rheochaos/sweep/settings.hpp"

namespace rheochaos::sweep {

struct Row {
  std::size_t task = 0, point = 0;
  int ix = 0, iy = 0, seed = 0;
  double phi = 0.0, sigma = 0.0, gamma = 0.0, length = 0.0;
  std::string initial;          // "flow" | "jammed"
  std::string status;           // "ok" | "failed" (the run could not be integrated)
  std::string kind;             // the class ("stationary", …, "chaotic"), or "failed"
  double period = 0.0;          // periodic: the period; else NaN
  int multiplicity = 0;
  double lambda1 = 0.0, lambda1_err = 0.0;  // NaN when not estimated
  double zero_one_K = 0.0;      // NaN when the 0–1 test did not run
  double mean_gdot = 0.0, std_gdot = 0.0;   // of ⟨γ̇⟩ over the averaging window
  double omega_peak = 0.0;      // dominant angular frequency of ⟨γ̇⟩; NaN if no spectrum was taken
  double t_average = 0.0;
  std::string notes;            // the classification's notes, or the failure, joined with " | "

  bool operator==(const Row&) const = default;
};

// Runs and classifies one task. Any std::exception from the run or its classification (a run
// that cannot be integrated or exceeds the step budget, a series the classification refuses) is
// a row with status "failed" and the reason in notes. Empty if `stop` ended the run (the task is
// not done). A point the model cannot take throws std::invalid_argument before the run
// (validate() first).
[[nodiscard]] std::optional<Row> run_task(const Settings& settings, std::size_t task,
                                          const std::atomic<bool>* stop = nullptr);

// The sweep file's columns, and a row as its cells and back (std::invalid_argument for cells
// that are not a row, naming the cell).
[[nodiscard]] const std::vector<std::string>& row_columns();
[[nodiscard]] std::vector<std::string> to_cells(const Row& row);
[[nodiscard]] Row from_cells(const std::vector<std::string>& cells);

}  // namespace rheochaos::sweep

#pragma once
// The summary of a DEM run (what `rheochaos dem … --json` prints and DIR/summary.json holds):
// typed name/value fields in one vocabulary for every protocol (notes/dem.md lists them), the
// points of a flow curve, warnings (error bars that could not be estimated), a short text for
// terminals and, for a stopped run, where it stopped.
//
// Vocabulary: the averages of single runs use `integrate`'s keys (mean_gdot, std_gdot, samples)
// plus gdot_err, sigma_xy, sigma_err, pressure, pressure_err, sigma_imposed, sigma_xy_contact,
// coordination, sliding_fraction; flow-curve points the columns of flowcurve.csv (rate,
// rate_err, …); an error that could not be estimated is NaN (JSON null) with `<error>_why`.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "rheochaos/dem/protocol_runs.hpp"

namespace rheochaos::recording {

struct DemSummary {
  using Value = std::variant<std::string, double, std::int64_t, bool>;  // NaN: not available (null)
  using Fields = std::vector<std::pair<std::string, Value>>;
  Fields fields;
  bool flow_curve = false;            // a scan: `points` is its list (maybe empty)
  std::vector<Fields> points;         // flow curves: one per completed point
  std::vector<std::string> warnings;  // one line each
  std::string text;                   // a few lines for a terminal
  std::string stopped_at;             // stopped runs: "at strain 0.4", "at t = 8", "after 1 of 3 points"
};

struct SummaryContext {
  std::optional<double> resumed_from;        // the clock of the resumed state
  std::optional<std::string> checkpoint;     // the checkpoint file written, if any
  DemSummary::Fields settings;               // what the run was asked for (rate, strain_requested, …)
  std::size_t points_requested = 0;          // flow curves
};

[[nodiscard]] DemSummary summarize(const dem::RunOutcome& outcome, const SummaryContext& context);

// The averages as summary fields: keys of single runs (mean_gdot, gdot_err, …) or of
// flow-curve points (rate, rate_err, …).
[[nodiscard]] DemSummary::Fields steady_state_fields(const dem::SteadyState& s, bool as_point);

}  // namespace rheochaos::recording

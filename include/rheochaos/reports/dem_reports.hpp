#pragma once
// The JSON form of a DEM run's summary (recording::summarize; notes/dem.md lists the fields):
// what `rheochaos dem … --json` prints and DIR/summary.json holds. NaN values are null; flow
// curves have `points`, one object per completed point.
#include <nlohmann/json.hpp>

#include "rheochaos/recording/dem_files.hpp"
#include "rheochaos/recording/dem_summary.hpp"

namespace rheochaos::reports {

[[nodiscard]] nlohmann::json to_json(const recording::DemSummary::Fields& fields);
[[nodiscard]] nlohmann::json to_json(const recording::DemSummary& summary);
// `dem export-lammps --json`: data, input, steps, particles (and configuration, gap).
[[nodiscard]] nlohmann::json to_json(const recording::LammpsExportFiles& files);
// `dem lammps-thermo --json`: the summary's fields and the log's columns.
[[nodiscard]] nlohmann::json to_json(const recording::LammpsThermo& thermo);

}  // namespace rheochaos::reports

#pragma once
// LAMMPS logs as inputs of `rheochaos fit`, through the thermo reader of dem/lammps.hpp: a log of
// the rate-controlled deck (`dem export-lammps --rate`) is one flow-curve point, a log of the
// stress-controlled deck (`--sigma`, optionally with a step) is a time series of the mean
// strain rate for the Γ fits. A log is recognised by content (is_lammps_log) or named as one.
#include <filesystem>
#include <limits>
#include <string>

#include "rheochaos/base/statistics.hpp"
#include "rheochaos/fit/gamma_fit.hpp"
#include "rheochaos/fit/gamma_statistics_fit.hpp"

namespace rheochaos::recording {

// How a fit input is read: by content (automatic), as a CSV table, or as a LAMMPS log.
enum class DataFormat { automatic, csv, lammps };
// "auto" | "csv" | "lammps"; std::invalid_argument naming the value otherwise.
[[nodiscard]] DataFormat parse_data_format(const std::string& name);
// Whether the file is a LAMMPS log: its first non-blank line starts with "LAMMPS (", the banner
// every log.lammps (and LAMMPS's screen output) begins with. False for an unreadable file.
[[nodiscard]] bool is_lammps_log(const std::filesystem::path& path);
// format == lammps, or automatic and is_lammps_log.
[[nodiscard]] bool reads_as_lammps(const std::filesystem::path& path, DataFormat format);

// φ from the deck's title as LAMMPS echoes it into the log: `dem export-lammps` of a generated
// packing writes "# rheochaos dem export: N=… phi=0.8 seed=…". NaN if there is no such line (a
// deck from a configuration file, or not ours).
[[nodiscard]] double lammps_log_phi(const std::filesystem::path& path);

// Averaging of a rate-controlled log's shear stress, as `dem lammps-thermo` does it
// (dem::thermo_stress): the rows with v_strain > transient, `blocks` blocks for the error.
struct LammpsAveraging {
  double transient = 0.3;  // strain; `dem flowcurve`'s default per rate
  int blocks = 10;
};

// One flow-curve point from the log of a rate-controlled run: the imposed rate
// (dem::thermo_rate), the total shear stress v_sigma_xy averaged after the transient with its
// block error (NaN with `why` when it cannot be estimated, as in the DEM's flowcurve.csv) and
// φ (lammps_log_phi). Throws std::invalid_argument naming the file: unreadable, no thermo table,
// a stress-controlled log (column v_gdot), a table without v_strain or v_sigma_xy, no row after
// the transient.
struct LammpsFlowPoint {
  double phi = std::numeric_limits<double>::quiet_NaN();
  double rate = 0.0;
  base::BlockAverage sigma_xy;
};
[[nodiscard]] LammpsFlowPoint read_lammps_flow_point(const std::filesystem::path& path, const LammpsAveraging& averaging);

// The mean strain rate of a stress-controlled log (Time, v_gdot = V_wall/H) as the Γ fits take
// it from a time_series.csv (read_step_response, read_rate_series: the same rows as from the
// time_series.csv that `dem lammps-thermo` writes). Throws std::invalid_argument naming the
// file: unreadable, no thermo table, a rate-controlled log (its rate is imposed: nothing to fit
// Γ to), no v_gdot column.
[[nodiscard]] fit::StepResponseData lammps_step_response(const std::filesystem::path& path, double t_step);
[[nodiscard]] fit::RateSeriesData lammps_rate_series(const std::filesystem::path& path, double t_start);

}  // namespace rheochaos::recording

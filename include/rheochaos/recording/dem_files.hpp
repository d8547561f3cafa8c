#pragma once
// Small DEM files: text configurations (`dem shear --input`, written by `dem export-lammps`),
// the LAMMPS deck and data file, and LAMMPS logs read back (lammps_thermo.csv with every thermo
// column, time_series.csv in the DEM time-series format).
#include <filesystem>
#include <optional>

#include "rheochaos/dem/lammps.hpp"
#include "rheochaos/dem/protocols.hpp"
#include "rheochaos/dem/run_settings.hpp"
#include "rheochaos/io/csv_writer.hpp"
#include "rheochaos/recording/dem_summary.hpp"

namespace rheochaos::recording {

// Text: first line "lx ly", then one "x y radius" line per disk (masses 1), periodic box.
// Throws std::invalid_argument naming the file for an unreadable or malformed file, no disks,
// or disks overlapping by more than max_overlap (dem::check_configuration).
[[nodiscard]] dem::Packing read_configuration(const std::filesystem::path& path, double max_overlap = 0.05);
void write_configuration(const std::filesystem::path& path, const dem::Packing& packing);

// dir/data.dem and dir/in.dem. Throws std::runtime_error naming a file that cannot be written.
void write_lammps_deck(const std::filesystem::path& dir, const dem::LammpsExport& deck);

// The LAMMPS deck for the system's packing: Lees–Edwards shear at `rate` for `strain`, or with
// `sigma` the stress-control deck (walls geometry with `layer`) for `t_end`.
struct LammpsExportRequest {
  double rate = 1e-2, strain = 1.0;
  std::uint64_t thermo_every = 20;
  std::optional<double> sigma;
  std::optional<double> sigma_final;  // stress control: a step from sigma to this at t_change
  double t_end = 100.0, layer = 1.5, t_change = 0.0;
};
struct LammpsExportFiles {
  std::filesystem::path data, input;
  std::optional<std::filesystem::path> configuration;  // shear: the packing for `dem shear --input`
  std::uint64_t steps = 0;
  std::size_t particles = 0;
  std::optional<double> gap;  // stress control: the gap H between the layers
};
// Prepares the packing, checks the time step, then creates `dir` and writes data.dem, in.dem
// (and configuration.txt for shear). Bad settings throw std::invalid_argument before anything
// is created.
[[nodiscard]] LammpsExportFiles export_lammps_files(const std::filesystem::path& dir, const dem::SystemSettings& system,
                                                    const dem::NumericsSettings& numerics,
                                                    const LammpsExportRequest& request);

// What `dem lammps-thermo` reports: rows, and the shear stress block-averaged after `transient`
// (sigma_xy_contact, sigma_xy_contact_err, sigma_xy, sigma_err, samples; dem::thermo_stress).
[[nodiscard]] DemSummary thermo_summary(const dem::ThermoTable& table, double transient, int blocks);

// The thermo table of a LAMMPS log; std::invalid_argument naming the file if it is unreadable
// or has no thermo table.
[[nodiscard]] dem::ThermoTable read_lammps_log(const std::filesystem::path& path);
// dir/lammps_thermo.csv (every column) and, if the log has a Time column, dir/time_series.csv
// (dem::thermo_samples in the DEM time-series format).
void write_thermo_files(const std::filesystem::path& dir, const dem::ThermoTable& table, const io::Metadata& metadata);

// `dem lammps-thermo LOG`: the log's thermo table, its summary and, with a directory (created if
// needed), its files (write_thermo_files, provenance and the log named).
struct LammpsThermo {
  dem::ThermoTable table;
  DemSummary summary;
};
[[nodiscard]] LammpsThermo read_lammps_thermo(const std::filesystem::path& log, double transient, int blocks,
                                              const std::filesystem::path& output_dir = {});

}  // namespace rheochaos::recording

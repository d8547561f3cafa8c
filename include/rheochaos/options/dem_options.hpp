#pragma once
// The options of the DEM commands (collide, shear, flowcurve, stress, export-lammps,
// lammps-thermo) and the run request they fill, shared by the CLI and the Python module.
#include <filesystem>
#include <optional>
#include <string>

#include "rheochaos/base/drive.hpp"
#include "rheochaos/dem/protocol_runs.hpp"
#include "rheochaos/dem/protocols.hpp"
#include "rheochaos/options/option_table.hpp"
#include "rheochaos/recording/dem_files.hpp"
#include "rheochaos/recording/dem_recorder.hpp"

namespace rheochaos::options {

struct DemRequest {
  DemRequest();
  // The system: contact k and eta for the normal and tangential springs alike.
  dem::SystemSettings system;
  dem::NumericsSettings numerics;
  double k = 1.0, eta = 1.0;
  std::string input;  // a configuration file instead of a prepared packing
  // A run's files.
  dem::OutputSchedule output;
  int field_bins = 16, map_cells = 0, blocks = 10;
  bool resume = false, force = false;
  double stop_after = 0.0;  // test hook: strain/time (single runs) or points (scans)
  // The protocols.
  dem::ShearProtocol shear;
  dem::RateScan rates;
  dem::StressScan stresses;  // a stress scan is asked for by giving its sigmas
  std::string drive_kind = "constant";
  base::Drive drive = base::Drive::constant(0.01);
  dem::WallsProtocol walls;
  dem::FeedbackProtocol feedback;  // feedback_time > 0: Lees-Edwards rate feedback instead of walls
  recording::LammpsExportRequest lammps;
  dem::CollisionSettings collision;
  std::string log;         // lammps-thermo: the LAMMPS log
  double transient = 0.0;  // lammps-thermo: strain (time without a v_strain column) discarded

  [[nodiscard]] dem::ContactParameters contact() const;
  // The run of `protocol` on this system (reads --input); throws std::invalid_argument.
  template <class P>
  [[nodiscard]] dem::Run<P> make_run(P protocol) const;
  // The walls or feedback protocol of `dem stress` (drive kind parsed).
  [[nodiscard]] dem::WallsProtocol walls_protocol() const;
  [[nodiscard]] dem::FeedbackProtocol feedback_protocol() const;
  [[nodiscard]] recording::DemOutputSettings output_settings(const std::filesystem::path& directory,
                                                             const std::string& command) const;
};

// Each DEM command's options (clock: "strain" or "time" for its checkpoints and --stop-after).
void add_collide_options(OptionTable& table, DemRequest& request);
void add_shear_options(OptionTable& table, DemRequest& request);
void add_flow_curve_scan_options(OptionTable& table, DemRequest& request);
void add_stress_options(OptionTable& table, DemRequest& request);
void add_export_lammps_options(OptionTable& table, DemRequest& request);
void add_lammps_thermo_options(OptionTable& table, DemRequest& request);

template <class P>
dem::Run<P> DemRequest::make_run(P protocol) const {
  dem::Run<P> run{system, numerics, std::move(protocol), output, std::nullopt};
  run.system.contact = contact();
  run.system.packing.skin = run.numerics.skin;
  if (!input.empty()) run.system.configuration = recording::read_configuration(input);
  run.protocol.blocks = blocks;
  return run;
}

}  // namespace rheochaos::options

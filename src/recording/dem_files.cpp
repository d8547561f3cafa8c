#include "rheochaos/recording/dem_files.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/output_directory.hpp"
#include "rheochaos/recording/dem_time_series.hpp"

namespace rheochaos::recording {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace

dem::Packing read_configuration(const std::filesystem::path& path, double max_overlap) {
  const std::string name = path.string();
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read configuration file '" + name + "'");
  dem::Packing pk;
  if (!(in >> pk.box.lx >> pk.box.ly)) throw std::invalid_argument("configuration '" + name + "': no 'lx ly' header");
  double x = 0.0, y = 0.0, r = 0.0;
  while (in >> x >> y >> r) pk.particles.add(x, y, r);
  if (!in.eof()) {
    throw std::invalid_argument("configuration '" + name + "': malformed line after disk " +
                                std::to_string(pk.particles.size()));
  }
  if (pk.particles.size() == 0) throw std::invalid_argument("configuration '" + name + "' has no disks");
  dem::check_configuration(pk.particles, pk.box, max_overlap);
  return pk;
}

void write_configuration(const std::filesystem::path& path, const dem::Packing& packing) {
  std::string text;
  char line[128];
  std::snprintf(line, sizeof line, "%.17g %.17g\n", packing.box.lx, packing.box.ly);
  text += line;
  const auto& p = packing.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p.x[i], p.y[i], p.radius[i]);
    text += line;
  }
  write_text(path, text);
}

void write_lammps_deck(const std::filesystem::path& dir, const dem::LammpsExport& deck) {
  write_text(dir / "data.dem", deck.data);
  write_text(dir / "in.dem", deck.input);
}

LammpsExportFiles export_lammps_files(const std::filesystem::path& dir, const dem::SystemSettings& system,
                                      const dem::NumericsSettings& numerics, const LammpsExportRequest& request) {
  system.validate();
  numerics.validate();
  const auto settings = dem::simulation_settings(system, numerics);
  dem::Packing pk = system.periodic_packing();
  if (request.sigma_final && !request.sigma) throw std::invalid_argument("--sigma-final needs --sigma (the stress-control deck)");
  if (request.sigma) pk = dem::make_wall_geometry(pk, dem::WallSetup{request.layer});
  dem::check_time_step(settings.dt, dem::shortest_contact_time(pk.particles, settings.contact));
  std::string title = "rheochaos dem export: N=" + std::to_string(pk.particles.size());
  if (!system.configuration) {
    title += " phi=" + base::format_value(system.packing.phi) + " seed=" + std::to_string(system.packing.seed);
  }
  dem::LammpsExport deck;
  LammpsExportFiles files;
  if (request.sigma) {
    dem::LammpsWallSettings ws{settings.contact, settings.dt,          settings.skin, *request.sigma,
                               request.t_end,    request.thermo_every, "data.dem",    title};
    ws.title += " sigma=" + base::format_value(*request.sigma);
    if (request.sigma_final) {
      ws.sigma_final = request.sigma_final;
      ws.t_change = request.t_change;
      ws.title += " sigma_final=" + base::format_value(*request.sigma_final) + " t_change=" +
                  base::format_value(request.t_change);
    }
    deck = dem::export_lammps_walls(pk.particles, pk.box, ws);
    files.gap = dem::wall_gap(pk.particles);
  } else {
    dem::LammpsDeckSettings ls{settings.contact, settings.dt,          settings.skin, request.rate,
                               request.strain,   request.thermo_every, "data.dem",    title};
    deck = dem::export_lammps(pk.particles, pk.box, ls);
  }
  io::create_output_directory(dir);
  write_lammps_deck(dir, deck);
  files.data = dir / "data.dem";
  files.input = dir / "in.dem";
  if (!request.sigma) {
    files.configuration = dir / "configuration.txt";
    write_configuration(*files.configuration, pk);
  }
  files.steps = deck.steps;
  files.particles = pk.particles.size();
  return files;
}

dem::ThermoTable read_lammps_log(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot read LAMMPS log '" + path.string() + "'");
  try {
    return dem::read_lammps_thermo(in);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(path.string() + ": " + e.what());
  }
}

void write_thermo_files(const std::filesystem::path& dir, const dem::ThermoTable& table, const io::Metadata& metadata) {
  {
    io::CsvWriter csv(dir / "lammps_thermo.csv", table.columns, metadata);
    for (const auto& row : table.rows) csv.write_row(row);
  }
  if (std::find(table.columns.begin(), table.columns.end(), "Time") == table.columns.end()) return;
  auto meta = metadata;
  meta.emplace_back("columns_from_lammps", dem::thermo_sample_sources(table));
  DemTimeSeriesWriter series(dir / "time_series.csv", meta);
  for (const auto& sample : dem::thermo_samples(table)) series.write(sample);
}

DemSummary thermo_summary(const dem::ThermoTable& table, double transient, int blocks) {
  DemSummary s;
  s.fields.emplace_back("rows", static_cast<std::int64_t>(table.rows.size()));
  const auto stress = dem::thermo_stress(table, transient, blocks);
  char line[160];
  std::snprintf(line, sizeof line, "%zu thermo rows\n", table.rows.size());
  s.text = line;
  if (!stress.has_stress) return s;
  s.fields.emplace_back("sigma_xy_contact", stress.sigma_xy_contact.mean);
  s.fields.emplace_back("sigma_xy_contact_err", stress.sigma_xy_contact.error);
  s.fields.emplace_back("sigma_xy", stress.sigma_xy.mean);
  s.fields.emplace_back("sigma_err", stress.sigma_xy.error);
  s.fields.emplace_back("samples", static_cast<std::int64_t>(stress.sigma_xy.samples));
  if (stress.sigma_xy.why) {
    s.fields.emplace_back("sigma_err_why", *stress.sigma_xy.why);
    s.warnings.push_back("no error bar for sigma_xy: " + *stress.sigma_xy.why);
  }
  std::snprintf(line, sizeof line, "sigma_xy (contact) = %.6g +- %.2g, sigma_xy = %.6g +- %.2g over %zu rows\n",
                stress.sigma_xy_contact.mean, stress.sigma_xy_contact.error, stress.sigma_xy.mean, stress.sigma_xy.error,
                stress.sigma_xy.samples);
  s.text += line;
  return s;
}

}  // namespace rheochaos::recording

namespace rheochaos::recording {

LammpsThermo read_lammps_thermo(const std::filesystem::path& log, double transient, int blocks,
                                const std::filesystem::path& output_dir) {
  LammpsThermo out{read_lammps_log(log), {}};
  out.summary = thermo_summary(out.table, transient, blocks);
  if (!output_dir.empty()) {
    auto meta = io::provenance();
    meta.emplace_back("source", "LAMMPS log " + log.string());
    write_thermo_files(io::create_output_directory(output_dir), out.table, meta);
  }
  return out;
}

}  // namespace rheochaos::recording

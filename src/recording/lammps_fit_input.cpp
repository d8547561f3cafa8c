#include "rheochaos/recording/lammps_fit_input.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/recording/dem_files.hpp"

namespace rheochaos::recording {
namespace {

bool has_column(const dem::ThermoTable& t, const std::string& name) {
  return std::find(t.columns.begin(), t.columns.end(), name) != t.columns.end();
}

std::string columns_of(const dem::ThermoTable& t) {
  std::string text;
  for (const auto& c : t.columns) text += (text.empty() ? "" : ", ") + c;
  return text;
}

// The thermo table of a stress-controlled log with its mean strain rate; the refusals of the
// Γ fits' readers.
std::pair<std::vector<double>, std::vector<double>> stress_controlled_rate(const std::filesystem::path& path) {
  const dem::ThermoTable table = read_lammps_log(path);
  const std::string name = path.string();
  if (dem::thermo_control(table) == dem::ThermoControl::rate) {
    throw std::invalid_argument(name + ": a rate-controlled LAMMPS run (column v_strain, no v_gdot): its rate is imposed, "
                                       "so there is nothing to fit Gamma to (the Gamma fits take the stress-control "
                                       "deck, dem export-lammps --sigma)");
  }
  if (!has_column(table, "v_gdot") || !has_column(table, "Time")) {
    throw std::invalid_argument(name + ": the LAMMPS thermo table has no column '" +
                                (has_column(table, "Time") ? "v_gdot" : "Time") +
                                "' (the stress-control deck of dem export-lammps --sigma prints Time and v_gdot; it has " +
                                columns_of(table) + ")");
  }
  std::vector<double> t, gdot;
  for (const auto& s : dem::thermo_samples(table)) t.push_back(s.time), gdot.push_back(s.gamma_dot);
  return {t, gdot};
}

}  // namespace

DataFormat parse_data_format(const std::string& name) {
  if (name == "auto") return DataFormat::automatic;
  if (name == "csv") return DataFormat::csv;
  if (name == "lammps") return DataFormat::lammps;
  throw std::invalid_argument("--format '" + name + "' is not one of auto, csv, lammps");
}

bool is_lammps_log(const std::filesystem::path& path) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    return std::string_view(line).substr(first).starts_with("LAMMPS (");
  }
  return false;
}

bool reads_as_lammps(const std::filesystem::path& path, DataFormat format) {
  return format == DataFormat::lammps || (format == DataFormat::automatic && is_lammps_log(path));
}

double lammps_log_phi(const std::filesystem::path& path) {
  std::ifstream in(path);
  constexpr std::string_view title = "# rheochaos dem export:";
  for (std::string line; std::getline(in, line);) {
    if (!std::string_view(line).starts_with(title)) continue;
    const auto at = line.find(" phi=");
    if (at == std::string::npos) continue;
    const char* begin = line.data() + at + 5;
    const char* end = line.data() + line.size();
    double phi = 0.0;
    const auto parsed = std::from_chars(begin, end, phi);
    if (parsed.ec != std::errc() || (parsed.ptr != end && *parsed.ptr != ' ')) {
      throw std::invalid_argument(path.string() + ": the deck's title has 'phi=" + std::string(begin, end) +
                                  "', not a number");
    }
    return phi;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

LammpsFlowPoint read_lammps_flow_point(const std::filesystem::path& path, const LammpsAveraging& averaging) {
  const dem::ThermoTable table = read_lammps_log(path);
  const std::string name = path.string();
  if (averaging.blocks < 2) throw std::invalid_argument("blocks = " + std::to_string(averaging.blocks) + " must be >= 2");
  base::require_finite("transient", averaging.transient);
  if (dem::thermo_control(table) == dem::ThermoControl::stress) {
    throw std::invalid_argument(name + ": a stress-controlled LAMMPS run (column v_gdot) is no rate-controlled flow-curve "
                                       "point (fit flowcurve takes logs of dem export-lammps --rate; fit gamma takes this one)");
  }
  for (const char* column : {"Time", "v_strain", "v_sigma_xy"}) {
    if (!has_column(table, column)) {
      throw std::invalid_argument(name + ": the LAMMPS thermo table has no column '" + column +
                                  "' (the rate-control deck of dem export-lammps prints Time, v_strain, v_sigma_xy; it has " +
                                  columns_of(table) + ")");
    }
  }
  LammpsFlowPoint point;
  point.phi = lammps_log_phi(path);
  try {
    point.rate = dem::thermo_rate(table);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
  const auto sigma = table.column("v_sigma_xy");
  const auto strain = table.column("v_strain");
  std::vector<double> kept;
  for (std::size_t k = 0; k < sigma.size(); ++k) {
    if (strain[k] > averaging.transient) kept.push_back(sigma[k]);
  }
  if (kept.empty()) {
    throw std::invalid_argument(name + ": no thermo row after the transient strain " + base::format_value(averaging.transient) +
                                " (the run reached strain " + base::format_value(strain.back()) + ")");
  }
  point.sigma_xy = base::block_average(kept, static_cast<std::size_t>(averaging.blocks));
  return point;
}

fit::StepResponseData lammps_step_response(const std::filesystem::path& path, double t_step) {
  const auto [t, gdot] = stress_controlled_rate(path);
  fit::StepResponseData data;
  data.source = path.string();
  for (std::size_t i = 0; i < t.size(); ++i) {  // as read_step_response: after the step, timed from it
    if (t[i] > t_step) {
      data.t.push_back(t[i] - t_step);
      data.gdot.push_back(gdot[i]);
    }
  }
  return data;
}

fit::RateSeriesData lammps_rate_series(const std::filesystem::path& path, double t_start) {
  const auto [t, gdot] = stress_controlled_rate(path);
  fit::RateSeriesData data;
  data.source = path.string();
  for (std::size_t i = 0; i < t.size(); ++i) {  // as read_rate_series: the rows after t_start
    if (t[i] > t_start) {
      data.t.push_back(t[i]);
      data.gdot.push_back(gdot[i]);
    }
  }
  return data;
}

}  // namespace rheochaos::recording

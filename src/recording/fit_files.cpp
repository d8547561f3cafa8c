#include "rheochaos/recording/fit_files.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "rheochaos/io/csv_writer.hpp"
#include "rheochaos/io/flow_curve_reader.hpp"
#include "rheochaos/io/series_file.hpp"
#include "rheochaos/io/time_series_writer.hpp"

namespace rheochaos::recording {

fit::FlowCurveData read_flow_curve_data(const std::filesystem::path& path, const FlowCurveReading& how,
                                        std::size_t* dropped) {
  io::FlowCurveTable table;
  try {
    table = io::read_flow_curve(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // an unreadable or mismatched input file is bad input
  }
  fit::FlowCurveData d;
  d.source = path.string();
  d.phi = how.phi ? *how.phi : table.phi.value_or(d.phi);
  d.sigma = std::move(table.sigma);
  d.gdot = std::move(table.rate);
  if (!table.jammed.empty()) {
    d.jammed.resize(table.jammed.size());
    for (std::size_t i = 0; i < table.jammed.size(); ++i) d.jammed[i] = table.jammed[i] != 0.0;
  }
  if (how.jammed_below) (void)d.mark_jammed_below(*how.jammed_below);
  if (!how.ignore_errors) {
    d.sigma_err = std::move(table.sigma_err);
    d.gdot_err = std::move(table.rate_err);
  }
  const std::size_t n = how.drop_unestimated ? d.drop_unestimated_errors() : 0;
  if (dropped) *dropped = n;
  return d;
}

FlowCurveInput read_flow_curve_input(const std::filesystem::path& path, const FlowCurveReading& how) {
  if (!reads_as_lammps(path, how.format)) {
    FlowCurveInput in;
    in.data = read_flow_curve_data(path, how, &in.dropped);
    return in;
  }
  const LammpsFlowPoint point = read_lammps_flow_point(path, how.lammps);
  FlowCurveInput in;
  in.lammps_point = true;
  fit::FlowCurveData& d = in.data;
  d.source = path.string();
  d.phi = how.phi ? *how.phi : point.phi;
  d.sigma = {point.sigma_xy.mean};
  d.gdot = {point.rate};
  if (how.jammed_below) (void)d.mark_jammed_below(*how.jammed_below);
  if (!how.ignore_errors) {
    d.sigma_err = {point.sigma_xy.error};
    d.gdot_err = {0.0};
  }
  if (how.drop_unestimated) in.dropped = d.drop_unestimated_errors();
  if (d.size() > 0) d.validate();  // names the log, not a point of the assembled set
  return in;
}

std::vector<fit::FlowCurveData> assemble_flow_curves(std::vector<FlowCurveInput> inputs) {
  std::vector<fit::FlowCurveData> sets;
  std::vector<std::optional<double>> lammps_phi;  // per set: the φ of a set of LAMMPS points
  for (auto& in : inputs) {
    if (!in.lammps_point) {
      sets.push_back(std::move(in.data));
      lammps_phi.emplace_back();
      continue;
    }
    const fit::FlowCurveData& p = in.data;
    if (std::isnan(p.phi)) {
      throw std::invalid_argument(p.source + ": phi is not known (the log's deck title has no 'phi='): give --phi once per "
                                  "file, in order; the LAMMPS logs of one phi form one flow curve");
    }
    std::size_t k = 0;
    while (k < sets.size() && lammps_phi[k] != p.phi) ++k;
    if (k == sets.size()) {
      sets.emplace_back().phi = p.phi;
      lammps_phi.emplace_back(p.phi);
    }
    fit::FlowCurveData& set = sets[k];
    set.source += (set.source.empty() ? "" : ", ") + p.source;
    const std::size_t before = set.size();
    set.sigma.insert(set.sigma.end(), p.sigma.begin(), p.sigma.end());
    set.gdot.insert(set.gdot.end(), p.gdot.begin(), p.gdot.end());
    set.sigma_err.insert(set.sigma_err.end(), p.sigma_err.begin(), p.sigma_err.end());
    set.gdot_err.insert(set.gdot_err.end(), p.gdot_err.begin(), p.gdot_err.end());
    if (!p.jammed.empty() || !set.jammed.empty()) {
      set.jammed.resize(before, false);
      if (p.jammed.empty()) {
        set.jammed.resize(set.size(), false);
      } else {
        set.jammed.insert(set.jammed.end(), p.jammed.begin(), p.jammed.end());
      }
    }
  }
  return sets;
}

namespace {
// Whether the header row (the first line that is not a '#' comment) names `column`.
bool header_has(const std::filesystem::path& path, const std::string& column) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string name;
    while (std::getline(fields, name, ',')) {
      if (name == column) return true;
    }
    return false;
  }
  return false;
}
}  // namespace

fit::StepResponseData read_step_response(const std::filesystem::path& path, double t_step, DataFormat format) {
  if (reads_as_lammps(path, format)) return lammps_step_response(path, t_step);
  std::vector<io::TimeSeriesRow> rows;
  try {
    rows = io::read_time_series(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  std::vector<double> errors;
  if (header_has(path, "mean_gdot_err")) {
    const io::SeriesColumn column = io::read_series_column(path, "mean_gdot_err");
    if (column.values.size() < rows.size()) {
      throw std::invalid_argument(path.string() + ": mean_gdot_err has " + std::to_string(column.values.size()) +
                                  " values for " + std::to_string(rows.size()) + " rows");
    }
    errors = column.values;
  }
  fit::StepResponseData data;
  data.source = path.string();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].t > t_step) {
      data.t.push_back(rows[i].t - t_step);
      data.gdot.push_back(rows[i].mean_gdot);
      if (!errors.empty()) data.gdot_err.push_back(errors[i]);
    }
  }
  return data;
}

fit::RateSeriesData read_rate_series(const std::filesystem::path& path, double t_start, DataFormat format) {
  if (reads_as_lammps(path, format)) return lammps_rate_series(path, t_start);
  // t and mean_gdot only, so the DEM's two-column series are read too.
  const io::SeriesColumn column = io::read_series_column(path, "mean_gdot");
  fit::RateSeriesData data;
  data.source = path.string();
  for (std::size_t i = 0; i < column.t.size(); ++i) {
    if (column.t[i] > t_start) {
      data.t.push_back(column.t[i]);
      data.gdot.push_back(column.values[i]);
    }
  }
  return data;
}

void write_residuals(const std::filesystem::path& path, const std::vector<fit::FlowCurveData>& data,
                     const fit::FlowCurveFit& f) {
  io::CsvWriter csv(path, {"set", "phi", "sigma", "gdot", "gdot_fit", "residual", "jammed"}, io::provenance());
  std::size_t next_constraint = 0;
  for (std::size_t k = 0; k < data.size(); ++k) {
    std::size_t flowing = 0;
    for (std::size_t i = 0; i < data[k].size(); ++i) {
      if (data[k].is_jammed(i)) {  // a constraint: the fitted g(σ) there, no residual
        const double g = f.constraints.at(next_constraint++).g;
        csv.write_row({static_cast<double>(k), data[k].phi, data[k].sigma[i], data[k].gdot[i], g, std::nan(""), 1.0});
        continue;
      }
      csv.write_row({static_cast<double>(k), data[k].phi, data[k].sigma[i], data[k].gdot[i], f.fitted[k][flowing],
                     f.residuals[k][flowing], 0.0});
      ++flowing;
    }
  }
}

}  // namespace rheochaos::recording

#include "rheochaos/recording/stability_files.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rheochaos/base/validation.hpp"
#include "rheochaos/io/csv_writer.hpp"
#include "rheochaos/io/output_directory.hpp"

namespace rheochaos::recording {
namespace {

using base::format_value;

io::Metadata metadata(const char* command, const model::ModelParameters& params, io::Metadata extra) {
  auto meta = io::provenance();
  meta.emplace_back("command", command);
  for (auto& e : extra) meta.push_back(std::move(e));
  meta.emplace_back("model", params.description());
  return meta;
}

std::filesystem::path directory(const std::filesystem::path& dir) { return io::create_output_directory(dir); }

double lo_or_nan(const std::optional<base::Interval>& i) { return i ? i->lo : std::nan(""); }
double hi_or_nan(const std::optional<base::Interval>& i) { return i ? i->hi : std::nan(""); }

std::string regime(const stability::FlowCurvePoint& r) { return std::string(stability::to_string(r.regime)); }

}  // namespace

void write_dispersion(const std::filesystem::path& dir, const stability::PointAnalysis& a,
                      const model::ModelParameters& params) {
  const auto meta = metadata("stability", params,
                             {{"state", std::string(stability::to_string(a.state))},
                              {"phi", format_value(a.query.phi)},
                              {"sigma", format_value(a.query.sigma)}});
  io::CsvWriter csv(directory(dir) / "dispersion.csv",
                    {"k", "re_omega_hydrodynamic", "im_omega_hydrodynamic", "re_omega_relaxational",
                     "im_omega_relaxational"},
                    meta);
  for (const auto& d : a.dispersion) {
    csv.write_row({d.k, d.rates.hydrodynamic.real(), d.rates.hydrodynamic.imag(), d.rates.relaxational.real(),
                   d.rates.relaxational.imag()});
  }
}

void write_flow_curve_table(const std::filesystem::path& dir, const stability::FlowCurveTable& t,
                            const model::ModelParameters& params) {
  const auto meta = metadata("flowcurve", params, {{"phi", format_value(t.phi)}, {"a", format_value(t.flow_curve.a)}});
  io::CsvWriter csv(directory(dir) / "flowcurve.csv", {"sigma", "gdot", "gdot0", "dgdot_dsigma", "regime"}, meta);
  for (const auto& r : t.rows) csv.write_row({r.sigma, r.gdot, r.gdot0, r.dgdot_dsigma}, regime(r));
}

void write_phase_diagram(const std::filesystem::path& dir, const stability::PhaseDiagram& d,
                         const model::ModelParameters& params) {
  const auto meta = metadata("phase-diagram", params,
                             {{"boundary_condition", std::string(model::to_string(d.query.bc))}});
  std::vector<std::string> columns{"phi", "a", "unstable_lo", "unstable_hi", "jammed_lo", "jammed_hi",
                                   "time_dependent_lo", "time_dependent_hi"};
  for (double length : d.query.lengths) {
    columns.push_back("time_dependent_L" + format_value(length) + "_lo");
    columns.push_back("time_dependent_L" + format_value(length) + "_hi");
  }
  io::CsvWriter diagram(directory(dir) / "phase_diagram.csv", columns, meta);
  for (std::size_t i = 0; i < d.infinite.size(); ++i) {
    const auto& b = d.infinite[i];
    std::vector<double> row{b.phi, b.a, lo_or_nan(b.unstable_flow), hi_or_nan(b.unstable_flow),
                            lo_or_nan(b.jammed), hi_or_nan(b.jammed), lo_or_nan(b.time_dependent),
                            hi_or_nan(b.time_dependent)};
    for (const auto& f : d.finite) {
      row.push_back(lo_or_nan(f[i].time_dependent_finite));
      row.push_back(hi_or_nan(f[i].time_dependent_finite));
    }
    diagram.write_row(row);
  }
  io::CsvWriter paths(dir / "paths.csv", {"path", "phi", "sigma", "gdot", "dgdot_dsigma", "regime"}, meta);
  for (std::size_t p = 0; p < d.paths.size(); ++p) {
    for (const auto& r : d.paths[p].rows) {
      paths.write_row({static_cast<double>(p + 1), d.paths[p].phi, r.sigma, r.gdot, r.dgdot_dsigma}, regime(r));
    }
  }
}

}  // namespace rheochaos::recording

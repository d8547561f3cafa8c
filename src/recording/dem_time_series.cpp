#include "rheochaos/recording/dem_time_series.hpp"

#include <limits>
#include <span>

namespace rheochaos::recording {
namespace {

io::TimeSeriesRow standard_row(const dem::Sample& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {s.time, s.gamma_dot, s.wall_velocity, s.sigma_xy, s.sigma_xy, nan, nan, static_cast<double>(s.step),
          nan,    nan};
}

std::vector<double> extra_row(const dem::Sample& s) {
  return {s.sigma_imposed, s.sigma_xy,     s.strain,           s.sigma_xy,         s.sigma_xy_contact,
          s.pressure,      s.coordination, s.sliding_fraction, s.wall_displacement};
}

}  // namespace

const std::vector<std::string>& dem_extra_columns() {
  static const std::vector<std::string> columns{"sigma_imposed",    "mean_sigma", "strain",
                                                "sigma_xy",         "sigma_xy_contact", "pressure",
                                                "coordination",     "sliding_fraction", "wall_displacement"};
  return columns;
}

const std::vector<std::string>& dem_time_series_columns() {
  static const std::vector<std::string> columns = [] {
    auto all = io::time_series_columns();
    all.insert(all.end(), dem_extra_columns().begin(), dem_extra_columns().end());
    return all;
  }();
  return columns;
}

DemTimeSeriesWriter::DemTimeSeriesWriter(const std::filesystem::path& path, const io::Metadata& metadata)
    : series_(path, metadata, dem_extra_columns()) {}

DemTimeSeriesWriter DemTimeSeriesWriter::resume(const std::filesystem::path& path, double t_keep) {
  return DemTimeSeriesWriter(io::TimeSeriesWriter::resume(path, t_keep, nullptr, dem_extra_columns()));
}

void DemTimeSeriesWriter::write(const dem::Sample& sample) { series_.write(standard_row(sample), extra_row(sample)); }

}  // namespace rheochaos::recording

#pragma once
// The time-series format shared by model and DEM runs (notes/io-formats.md): a CSV table
// (io::CsvWriter: "# key: value" metadata lines, one header row, 17 significant digits) with
// the columns
//   t, mean_gdot, wall_velocity, sigma_min, sigma_max, gdot_min, gdot_max, steps, rhs_evals, jac_evals
// one row per output time, flushed as written, optionally followed by a source's own columns
// (a DEM run's: sigma_imposed, mean_sigma, strain, sigma_xy, …). Solver counters are cumulative
// from the start of the run (a resumed run continues them); a source without a quantity writes nan.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "rheochaos/io/csv_writer.hpp"

namespace rheochaos::io {

struct TimeSeriesRow {
  double t = 0.0;
  double mean_gdot = 0.0;      // spatial mean of the strain rate, (1/L) ∫ γ̇ dy
  double wall_velocity = 0.0;  // velocity of the top wall relative to the bottom, ∫ γ̇ dy
  double sigma_min = 0.0, sigma_max = 0.0;
  double gdot_min = 0.0, gdot_max = 0.0;
  double steps = 0.0, rhs_evals = 0.0, jac_evals = 0.0;  // cumulative solver statistics
};

// The column names, in order.
[[nodiscard]] const std::vector<std::string>& time_series_columns();

class TimeSeriesWriter {
 public:
  // Creates (truncates) the file with the metadata lines and the header row: the standard
  // columns, then `extra_columns`.
  TimeSeriesWriter(const std::filesystem::path& path, const Metadata& metadata,
                   std::vector<std::string> extra_columns = {});

  // Reopens an existing time series to continue a run: keeps its metadata lines (adding
  // resumed_at_t) and every row with t <= t_keep, drops the rest and a torn last line, and
  // appends after them. The rewrite is atomic (temporary file + rename), so a kill during it
  // leaves the old or the new table. The kept rows are returned through `kept` if given. Throws
  // std::runtime_error naming the file if it is missing or lacks one of the columns.
  [[nodiscard]] static TimeSeriesWriter resume(const std::filesystem::path& path, double t_keep,
                                               std::vector<TimeSeriesRow>* kept = nullptr,
                                               std::vector<std::string> extra_columns = {});

  // `extra` holds the values of the extra columns, in order.
  void write(const TimeSeriesRow& row, std::span<const double> extra = {});
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::size_t rows() const { return rows_; }

 private:
  TimeSeriesWriter(std::filesystem::path path, std::unique_ptr<CsvWriter> csv, std::size_t rows,
                   std::size_t extra_columns);
  std::filesystem::path path_;
  std::unique_ptr<CsvWriter> csv_;
  std::size_t rows_ = 0;
  std::size_t extra_columns_ = 0;
};

// Reads a time-series file (any column order; missing known columns are an error). Throws
// std::runtime_error naming the file.
[[nodiscard]] std::vector<TimeSeriesRow> read_time_series(const std::filesystem::path& path);
// The "# key: value" metadata lines of a time-series file.
[[nodiscard]] Metadata read_csv_metadata(const std::filesystem::path& path);

}  // namespace rheochaos::io

#pragma once
// One column of a time series file against its time: a model or DEM run's time_series.csv, or
// any numeric table whose first column is t (read_numeric_table's formats).
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace rheochaos::io {

struct SeriesColumn {
  std::string name;  // the column's header name, or "column N" for an unnamed table
  std::vector<double> t, values;
};

// `column`: a header name, or a position counted from 1; empty: "mean_gdot" if present, else
// the second column. Time is the column named "t", else the first. Rows with t < t_min are left
// out. Throws std::invalid_argument naming the file or the column (unreadable or malformed
// file, a single column, no such column — listing the columns there are).
[[nodiscard]] SeriesColumn read_series_column(const std::filesystem::path& path, const std::string& column,
                                              double t_min = -std::numeric_limits<double>::infinity());

}  // namespace rheochaos::io

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "io_test_support.hpp"
#include "rheochaos/io/time_series_writer.hpp"

namespace rheochaos::io {
namespace {

TimeSeriesRow row(double t) {
  TimeSeriesRow r;
  r.t = t;
  r.mean_gdot = 0.1 + t / 3.0;
  r.wall_velocity = 2.0 * r.mean_gdot;
  r.sigma_min = -1e-4;
  r.sigma_max = 0.2;
  r.gdot_min = 0.0;
  r.gdot_max = 1.0 / 7.0;
  r.steps = 10 * t;
  r.rhs_evals = 25 * t;
  r.jac_evals = std::nan("");
  return r;
}

void expect_same(const TimeSeriesRow& a, const TimeSeriesRow& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.mean_gdot, b.mean_gdot);  // 17 digits round-trip exactly
  EXPECT_EQ(a.wall_velocity, b.wall_velocity);
  EXPECT_EQ(a.sigma_min, b.sigma_min);
  EXPECT_EQ(a.gdot_max, b.gdot_max);
  EXPECT_EQ(a.rhs_evals, b.rhs_evals);
  EXPECT_EQ(std::isnan(a.jac_evals), std::isnan(b.jac_evals));
}

TEST(TimeSeriesWriter, HeaderMetadataAndRowsRoundTrip) {
  io_test::TempDir dir("ts");
  const auto path = dir / "time_series.csv";
  {
    TimeSeriesWriter writer(path, {{"phi", "0.7975"}, {"source", "model"}});
    for (int k = 0; k < 4; ++k) writer.write(row(k));
    EXPECT_EQ(writer.rows(), 4u);
    // Flushed per row: readable while the writer is open.
    EXPECT_EQ(read_time_series(path).size(), 4u);
  }
  const auto text = io_test::slurp(path);
  EXPECT_NE(text.find("# phi: 0.7975\n"), std::string::npos);
  EXPECT_NE(text.find("\nt,mean_gdot,wall_velocity,sigma_min,sigma_max,gdot_min,gdot_max,steps,rhs_evals,jac_evals\n"),
            std::string::npos);
  const auto rows = read_time_series(path);
  ASSERT_EQ(rows.size(), 4u);
  for (int k = 0; k < 4; ++k) expect_same(rows[k], row(k));
  const auto meta = read_csv_metadata(path);
  ASSERT_EQ(meta.size(), 2u);
  EXPECT_EQ(meta[1], (std::pair<std::string, std::string>{"source", "model"}));
}

TEST(TimeSeriesWriter, ResumeKeepsRowsUpToTheCheckpointAndAppends) {
  io_test::TempDir dir("ts-resume");
  const auto path = dir / "time_series.csv";
  {
    TimeSeriesWriter writer(path, {{"phi", "0.8"}});
    for (int k = 0; k < 6; ++k) writer.write(row(0.5 * k));  // t = 0 … 2.5
  }
  std::vector<TimeSeriesRow> kept;
  {
    auto writer = TimeSeriesWriter::resume(path, 1.0, &kept);  // keeps 0, 0.5, 1.0
    ASSERT_EQ(kept.size(), 3u);
    EXPECT_EQ(writer.rows(), 3u);
    writer.write(row(1.5));
    writer.write(row(2.0));
  }
  const auto rows = read_time_series(path);
  ASSERT_EQ(rows.size(), 5u);
  for (int k = 0; k < 5; ++k) expect_same(rows[k], row(0.5 * k));
  const auto meta = read_csv_metadata(path);
  EXPECT_EQ(meta.front().first, "phi");
  EXPECT_EQ(meta.back(), (std::pair<std::string, std::string>{"resumed_at_t", "1"}));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename(), "time_series.csv");  // no temporary left behind
  }
}

TEST(TimeSeriesWriter, ATornLastRowIsDroppedButEarlierDamageIsAnError) {
  io_test::TempDir dir("ts-torn");
  const auto path = dir / "time_series.csv";
  {
    TimeSeriesWriter writer(path, {});
    writer.write(row(0));
    writer.write(row(1));
  }
  { std::ofstream(path, std::ios::app) << "2,0.3,0.6,"; }  // killed mid-row
  EXPECT_EQ(read_time_series(path).size(), 2u);
  std::vector<TimeSeriesRow> kept;
  { auto writer = TimeSeriesWriter::resume(path, 10.0, &kept); writer.write(row(2)); }
  ASSERT_EQ(kept.size(), 2u);
  const auto rows = read_time_series(path);
  ASSERT_EQ(rows.size(), 3u);
  expect_same(rows[2], row(2));

  const auto bad = dir / "bad.csv";
  { std::ofstream(bad) << "t,mean_gdot,wall_velocity,sigma_min,sigma_max,gdot_min,gdot_max,steps,rhs_evals,jac_evals\n"
                          "0,1,2,3,4,5,6,7,8,9\nx,1,2\n1,1,2,3,4,5,6,7,8,9\n"; }
  EXPECT_THROW((void)read_time_series(bad), std::runtime_error);
  const auto other = dir / "other.csv";
  { std::ofstream(other) << "phi,a\n0.8,1\n"; }
  EXPECT_THROW((void)TimeSeriesWriter::resume(other, 1.0), std::runtime_error);
  EXPECT_THROW((void)TimeSeriesWriter::resume(dir / "missing.csv", 1.0), std::runtime_error);
}

// A source's own columns after the standard ones: written, read by the standard reader, resumed
// (a file without them cannot be continued as such a series).
TEST(TimeSeriesWriter, ExtraColumnsFollowTheStandardOnesAndResume) {
  io_test::TempDir dir("series-extra");
  const auto path = dir / "series.csv";
  const std::vector<std::string> extra{"strain", "pressure"};
  {
    TimeSeriesWriter writer(path, {{"source", "dem"}}, extra);
    for (int k = 0; k < 4; ++k) writer.write(row(k), std::vector<double>{0.1 * k, 1.0 / (k + 3)});
    EXPECT_THROW(writer.write(row(9)), std::logic_error);  // the extra values are missing
  }
  const std::string text = io_test::slurp(path);
  EXPECT_NE(text.find("jac_evals,strain,pressure\n"), std::string::npos) << text;
  ASSERT_EQ(read_time_series(path).size(), 4u);
  std::vector<TimeSeriesRow> kept;
  {
    auto writer = TimeSeriesWriter::resume(path, 1.5, &kept, extra);
    EXPECT_EQ(writer.rows(), 2u);
    writer.write(row(2), std::vector<double>{0.2, 1.0 / 5});
  }
  const auto rows = read_time_series(path);
  ASSERT_EQ(rows.size(), 3u);
  expect_same(rows[2], row(2));
  const std::string after = io_test::slurp(path);
  EXPECT_NE(after.find("\n2,"), std::string::npos);
  EXPECT_EQ(after.find("\n3,"), std::string::npos);
  EXPECT_NE(after.find("# resumed_at_t: 1.5\n"), std::string::npos);
  {
    TimeSeriesWriter plain(dir / "plain.csv", {});
    plain.write(row(0));
  }
  EXPECT_THROW((void)TimeSeriesWriter::resume(dir / "plain.csv", 1.0, nullptr, extra), std::runtime_error);
}

}  // namespace
}  // namespace rheochaos::io

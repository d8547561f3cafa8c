// io::read_series_column (the column `spectrum` analyses), io::create_output_directory and
// ProgressBar::parse_mode.
#include <gtest/gtest.h>

#include <fstream>

#include "io_test_support.hpp"
#include "rheochaos/io/output_directory.hpp"
#include "rheochaos/io/progress_bar.hpp"
#include "rheochaos/io/series_file.hpp"

namespace {

using rheochaos::io::read_series_column;
using rheochaos::io_test::TempDir;

std::filesystem::path write(const TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(SeriesFile, DefaultsToMeanGdotAgainstTheNamedTimeColumn) {
  TempDir dir("series");
  const auto path = write(dir, "ts.csv", "# a comment\nstep,t,mean_gdot\n0,0,1.5\n1,0.5,2.5\n2,1,3.5\n");
  const auto s = read_series_column(path, "");
  EXPECT_EQ(s.name, "mean_gdot");
  EXPECT_EQ(s.t, (std::vector<double>{0, 0.5, 1}));
  EXPECT_EQ(s.values, (std::vector<double>{1.5, 2.5, 3.5}));
}

TEST(SeriesFile, PicksAColumnByNameOrPositionAndLeavesOutEarlyRows) {
  TempDir dir("series");
  const auto path = write(dir, "ts.csv", "t,a,b\n0,1,10\n1,2,20\n2,3,30\n");
  EXPECT_EQ(read_series_column(path, "b").values, (std::vector<double>{10, 20, 30}));
  const auto by_position = read_series_column(path, "2", 1.0);
  EXPECT_EQ(by_position.name, "a");
  EXPECT_EQ(by_position.t, (std::vector<double>{1, 2}));
  EXPECT_EQ(by_position.values, (std::vector<double>{2, 3}));
  // Unnamed tables: the second column, named by position.
  const auto plain = write(dir, "plain.txt", "0 5\n1 6\n");
  EXPECT_EQ(read_series_column(plain, "").name, "column 2");
}

TEST(SeriesFile, BadInputNamesTheColumnOrTheFile) {
  TempDir dir("series");
  const auto path = write(dir, "ts.csv", "t,a\n0,1\n1,2\n");
  try {
    (void)read_series_column(path, "gdot");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'gdot' is not a column of the table (t, a)"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)read_series_column(path, "3"), std::invalid_argument);
  EXPECT_THROW((void)read_series_column(write(dir, "one.csv", "t\n0\n1\n"), ""), std::invalid_argument);
  EXPECT_THROW((void)read_series_column(dir / "missing.csv", ""), std::invalid_argument);
}

TEST(OutputDirectory, CreatesParentsAndRefusesAFile) {
  TempDir dir("outdir");
  const auto nested = dir / "a/b/c";
  EXPECT_EQ(rheochaos::io::create_output_directory(nested), nested);
  EXPECT_TRUE(std::filesystem::is_directory(nested));
  EXPECT_NO_THROW((void)rheochaos::io::create_output_directory(nested));  // exists already
  const auto file = write(dir, "file", "x");
  EXPECT_THROW((void)rheochaos::io::create_output_directory(file), std::runtime_error);
}

TEST(ProgressBar, ParsesItsModes) {
  using Mode = rheochaos::io::ProgressBar::Mode;
  EXPECT_EQ(rheochaos::io::ProgressBar::parse_mode("auto"), Mode::automatic);
  EXPECT_EQ(rheochaos::io::ProgressBar::parse_mode("always"), Mode::always);
  EXPECT_EQ(rheochaos::io::ProgressBar::parse_mode("never"), Mode::never);
  EXPECT_THROW((void)rheochaos::io::ProgressBar::parse_mode("sometimes"), std::invalid_argument);
}

}  // namespace

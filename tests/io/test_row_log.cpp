// io::RowLog, the resumable row file of sweeps: rows read back on resume, a torn last line
// discarded and cut, other settings refused by the fingerprint, finalise() sorting by key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "rheochaos/io/row_log.hpp"
#include "run_process.hpp"

namespace {

using rheochaos::io::RowLog;
using rheochaos::io::RowLogHeader;
using rheochaos::testing::slurp;

RowLogHeader header(const std::string& fingerprint = "0123456789abcdef") {
  return {"test-table 1", fingerprint, {{"note", "a, b"}}, {"key", "value", "label"}};
}

std::filesystem::path fresh_file() { return rheochaos::testing::temp_dir("rowlog") / "rows.csv"; }

TEST(RowLog, AppendedRowsAreInTheFileAtOnceAndResumeReadsThemBack) {
  const auto path = fresh_file();
  {
    RowLog log(path, header(), RowLog::Open::create);
    log.append({"3", "0.5", "c"});
    log.append({"1", "nan", "a"});
    EXPECT_NE(slurp(path).find("1,nan,a\n"), std::string::npos) << "flushed as written";
  }
  RowLog log(path, header(), RowLog::Open::resume);
  EXPECT_EQ(log.resumed_rows(), 2u);
  EXPECT_FALSE(log.discarded_torn_line());
  EXPECT_TRUE(log.contains(1));
  EXPECT_TRUE(log.contains(3));
  EXPECT_FALSE(log.contains(2));
  EXPECT_EQ(log.rows().at(3), (std::vector<std::string>{"3", "0.5", "c"}));
  EXPECT_THROW(log.append({"3", "1", "again"}), std::invalid_argument) << "no row twice";
  log.append({"2", "7", "b"});
  log.finalise();
  const auto text = slurp(path);
  EXPECT_NE(text.find("key,value,label\n1,nan,a\n2,7,b\n3,0.5,c\n"), std::string::npos) << text;
  EXPECT_NE(text.find("# fingerprint: 0123456789abcdef\n"), std::string::npos);
  EXPECT_NE(text.find("# note: a; b\n"), std::string::npos) << "metadata sanitised";
}

TEST(RowLog, ATornLastLineIsDiscardedAndCutFromTheFile) {
  const auto path = fresh_file();
  {
    RowLog log(path, header(), RowLog::Open::create);
    log.append({"0", "1", "a"});
    log.append({"1", "2", "b"});
  }
  std::ofstream(path, std::ios::app) << "2,3.14";  // killed mid-row
  {
    RowLog log(path, header(), RowLog::Open::resume);
    EXPECT_TRUE(log.discarded_torn_line());
    EXPECT_EQ(log.resumed_rows(), 2u);
    EXPECT_FALSE(log.contains(2));
    log.append({"2", "3", "c"});
  }
  const auto text = slurp(path);
  EXPECT_NE(text.find("1,2,b\n2,3,c\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("3.14"), std::string::npos);
}

TEST(RowLog, AFileOfOtherSettingsIsRefusedAndLeftAlone) {
  const auto path = fresh_file();
  { RowLog(path, header(), RowLog::Open::create).append({"0", "1", "a"}); }
  const auto before = slurp(path);
  try {
    RowLog log(path, header("fedcba9876543210"), RowLog::Open::resume);
    FAIL() << "resumed a file of other settings";
  } catch (const rheochaos::io::FingerprintMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("fedcba9876543210"), std::string::npos) << e.what();
  }
  auto other_columns = header();
  other_columns.columns = {"key", "value"};
  EXPECT_THROW(RowLog(path, other_columns, RowLog::Open::resume), std::invalid_argument);
  EXPECT_THROW(RowLog(path, header(), RowLog::Open::create), std::invalid_argument) << "never overwrites";
  EXPECT_EQ(slurp(path), before);
}

TEST(RowLog, CorruptRowsAndBadCellsAreRefused) {
  const auto path = fresh_file();
  { RowLog(path, header(), RowLog::Open::create).append({"0", "1", "a"}); }
  std::ofstream(path, std::ios::app) << "1,2\n2,3,c\n";
  EXPECT_THROW(RowLog(path, header(), RowLog::Open::resume), std::runtime_error) << "a complete line of 2 cells";
  const auto other = fresh_file();
  RowLog log(other, header(), RowLog::Open::create);
  EXPECT_THROW(log.append({"x", "1", "a"}), std::invalid_argument) << "key not an integer";
  EXPECT_THROW(log.append({"0", "1"}), std::invalid_argument) << "cell count";
  EXPECT_THROW(log.append({"0", "1", "a,b"}), std::invalid_argument) << "a comma in a cell";
  EXPECT_EQ(RowLog::sanitise_cell("a,b\n\"c\""), "a;b 'c'");
}

}  // namespace

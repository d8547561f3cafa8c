#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <vector>

#include "io_test_support.hpp"
#include "rheochaos/io/hdf5_field_writer.hpp"

namespace rheochaos::io {
namespace {

std::vector<double> grid(std::size_t n) {
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = 2.0 * static_cast<double>(i) / static_cast<double>(n - 1);
  return y;
}

// A recognisable value of field k at row r, point i.
double value(int k, std::size_t r, std::size_t i) {
  return 100.0 * k + static_cast<double>(r) + 1e-3 * static_cast<double>(i);
}

void append_row(Hdf5FieldWriter& writer, std::size_t r, double t) {
  const std::size_t n = writer.points();
  std::vector<double> s(n), w(n), g(n);
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = value(0, r, i);
    w[i] = value(1, r, i);
    g[i] = value(2, r, i);
  }
  writer.append(t, s, w, g);
}

TEST(Hdf5FieldWriter, WritesAndReadsBackEveryRowAndAttribute) {
  io_test::TempDir dir("fields");
  const auto path = dir / "fields.h5";
  const auto y = grid(7);
  {
    Hdf5FieldWriter writer(path, y, {{"phi", 0.7975}, {"points", std::int64_t{7}}, {"scheme", std::string("fd2")}});
    for (std::size_t r = 0; r < 5; ++r) append_row(writer, r, 0.5 * static_cast<double>(r));
    EXPECT_EQ(writer.rows(), 5u);
    writer.set_attribute({"t_final", 2.0});
    writer.close();
  }
  const auto file = read_field_file(path);
  ASSERT_EQ(file.points(), 7u);
  ASSERT_EQ(file.rows(), 5u);
  EXPECT_EQ(file.y, y);
  for (std::size_t r = 0; r < 5; ++r) {
    EXPECT_DOUBLE_EQ(file.t[r], 0.5 * static_cast<double>(r));
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_EQ(file.sigma[r * 7 + i], value(0, r, i));
      EXPECT_EQ(file.w[r * 7 + i], value(1, r, i));
      EXPECT_EQ(file.gdot[r * 7 + i], value(2, r, i));
    }
  }
  const auto& a = file.attributes;
  EXPECT_EQ(find_attribute(a, "phi"), AttributeValue(0.7975));
  EXPECT_EQ(find_attribute(a, "points"), AttributeValue(std::int64_t{7}));
  EXPECT_EQ(find_attribute(a, "scheme"), AttributeValue(std::string("fd2")));
  EXPECT_EQ(find_attribute(a, "t_final"), AttributeValue(2.0));
  EXPECT_EQ(find_attribute(a, "format"), AttributeValue(std::string("rheochaos-fields")));
  for (const char* key : {"rheochaos_version", "git", "hdf5_version", "sundials_version", "fftw_version"}) {
    ASSERT_TRUE(find_attribute(a, key).has_value()) << key;
    EXPECT_FALSE(to_text(*find_attribute(a, key)).empty()) << key;
  }
  EXPECT_EQ(to_text(*find_attribute(a, "hdf5_version")).substr(0, 2), "1.");
}

TEST(Hdf5FieldWriter, RejectsMismatchedRowsAndBackwardTime) {
  io_test::TempDir dir("fields-bad");
  Hdf5FieldWriter writer(dir / "f.h5", grid(4), {});
  const std::vector<double> four(4, 1.0), three(3, 1.0);
  EXPECT_THROW(writer.append(0.0, four, three, four), std::invalid_argument);
  writer.append(1.0, four, four, four);
  EXPECT_THROW(writer.append(0.5, four, four, four), std::invalid_argument);
  EXPECT_EQ(writer.rows(), 1u);
  EXPECT_THROW(Hdf5FieldWriter(dir / "g.h5", std::vector<double>{}, {}), std::invalid_argument);
}

TEST(Hdf5FieldWriter, ReopenDropsRowsAfterTheCheckpointAndAppends) {
  io_test::TempDir dir("fields-reopen");
  const auto path = dir / "fields.h5";
  {
    Hdf5FieldWriter writer(path, grid(5), {{"sigma", 0.1}});
    for (std::size_t r = 0; r < 6; ++r) append_row(writer, r, static_cast<double>(r));  // t = 0..5
  }
  {
    auto writer = Hdf5FieldWriter::reopen(path, 2.5, 5);  // keeps t = 0, 1, 2
    EXPECT_EQ(writer.rows(), 3u);
    append_row(writer, 10, 3.0);
    EXPECT_THROW(append_row(writer, 11, 2.0), std::invalid_argument);  // before the last kept row
  }
  const auto file = read_field_file(path);
  ASSERT_EQ(file.rows(), 4u);
  EXPECT_EQ(file.t, (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
  EXPECT_EQ(file.sigma[2 * 5 + 1], value(0, 2, 1));
  EXPECT_EQ(file.gdot[3 * 5 + 4], value(2, 10, 4));
  EXPECT_EQ(find_attribute(file.attributes, "sigma"), AttributeValue(0.1));
  // A checkpoint time equal to a row's time keeps that row.
  EXPECT_EQ(Hdf5FieldWriter::reopen(path, 3.0, 5).rows(), 4u);
  EXPECT_THROW((void)Hdf5FieldWriter::reopen(path, 3.0, 6), std::runtime_error);
  EXPECT_THROW((void)Hdf5FieldWriter::reopen(dir / "missing.h5", 3.0, 5), std::runtime_error);
}

TEST(Hdf5FieldWriter, AKilledWriterLeavesEveryCompleteRowReadable) {
  io_test::TempDir dir("fields-kill");
  const auto path = dir / "fields.h5";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Child: write 20 rows, then die without closing anything (as SIGKILL would).
    try {
      Hdf5FieldWriter writer(path, grid(300), {{"phi", 0.8}});
      for (std::size_t r = 0; r < 20; ++r) append_row(writer, r, static_cast<double>(r));
      ::kill(::getpid(), SIGKILL);
    } catch (...) {
    }
    ::_exit(3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child did not die by SIGKILL";
  const auto file = read_field_file(path);
  ASSERT_EQ(file.rows(), 20u);
  EXPECT_EQ(file.t.back(), 19.0);
  EXPECT_EQ(file.w[19 * 300 + 299], value(1, 19, 299));
  // and it can be continued
  auto writer = Hdf5FieldWriter::reopen(path, 100.0, 300);
  EXPECT_EQ(writer.rows(), 20u);
}

TEST(Hdf5FieldWriter, ReadingANonFieldFileFailsNamingIt) {
  io_test::TempDir dir("fields-junk");
  const auto path = dir / "junk.h5";
  { std::ofstream(path) << "not hdf5\n"; }
  try {
    (void)read_field_file(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.h5"), std::string::npos) << e.what();
  }
}

// The DEM's profiles under their own names; the file lists them in `quantities`.
const std::vector<FieldQuantity> profiles{
    {"sigma", "stress", {}}, {"sliding_fraction", "sliding", {"w"}}, {"gdot", "rate", {}}};

TEST(Hdf5FieldWriter, NamedQuantitiesAreWrittenListedAndReadBack) {
  io_test::TempDir dir("fields-named");
  const auto path = dir / "fields.h5";
  {
    Hdf5FieldWriter writer(path, grid(4), {{"source", std::string("dem")}}, profiles);
    EXPECT_EQ(writer.quantities(), (std::vector<std::string>{"sigma", "sliding_fraction", "gdot"}));
    for (std::size_t r = 0; r < 3; ++r) append_row(writer, r, static_cast<double>(r));
    EXPECT_THROW(writer.append(5.0, {std::vector<double>(4, 0.0)}), std::invalid_argument);  // one row for three
  }
  const auto file = read_field_file(path);
  EXPECT_EQ(file.quantities, (std::vector<std::string>{"sigma", "sliding_fraction", "gdot"}));
  EXPECT_EQ(to_text(*find_attribute(file.attributes, "quantities")), "sigma,sliding_fraction,gdot");
  EXPECT_EQ(find_attribute(file.attributes, "format_version"), AttributeValue(std::int64_t{2}));
  EXPECT_TRUE(file.w.empty());
  const auto* sliding = file.quantity("sliding_fraction");
  ASSERT_NE(sliding, nullptr);
  EXPECT_EQ((*sliding)[2 * 4 + 3], value(1, 2, 3));
  EXPECT_EQ(file.quantity("w"), nullptr);
  EXPECT_EQ(file.gdot[4 + 1], value(2, 1, 1));
  // a model run cannot continue it: it has no w
  EXPECT_THROW((void)Hdf5FieldWriter::reopen(path, 10.0, 4), std::runtime_error);
  EXPECT_THROW(Hdf5FieldWriter(dir / "bad.h5", grid(4), {}, {{"y", "", {}}}), std::invalid_argument);
  EXPECT_THROW(Hdf5FieldWriter(dir / "twice.h5", grid(4), {}, {{"a", "", {}}, {"a", "", {}}}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
}

// A file of format version 1 — no `quantities`, the DEM's sliding fraction under /w — as
// rheochaos 0.1 wrote it: still read, and a DEM run resumes it under the old name.
TEST(Hdf5FieldWriter, VersionOneFilesAreReadAndResumedUnderTheirOldNames) {
  io_test::TempDir dir("fields-v1");
  const auto path = dir / "fields.h5";
  {
    Hdf5FieldWriter writer(path, grid(4), {});
    for (std::size_t r = 0; r < 4; ++r) append_row(writer, r, static_cast<double>(r));
  }
  {  // make it a version-1 file
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    EXPECT_GE(H5Adelete(file, "quantities"), 0);
    const hid_t attribute = H5Aopen(file, "format_version", H5P_DEFAULT);
    const std::int64_t one = 1;
    EXPECT_GE(H5Awrite(attribute, H5T_NATIVE_INT64, &one), 0);
    H5Aclose(attribute);
    H5Fclose(file);
  }
  auto old = read_field_file(path);
  EXPECT_EQ(old.quantities, (std::vector<std::string>{"sigma", "w", "gdot"}));
  ASSERT_EQ(old.quantity("sliding_fraction", {"w"}), &old.w);
  {
    auto writer = Hdf5FieldWriter::reopen(path, 1.5, 4, profiles);  // keeps t = 0, 1
    EXPECT_EQ(writer.quantities(), (std::vector<std::string>{"sigma", "w", "gdot"}));
    append_row(writer, 7, 2.0);
  }
  const auto resumed = read_field_file(path);
  ASSERT_EQ(resumed.rows(), 3u);
  EXPECT_EQ(resumed.w[2 * 4 + 1], value(1, 7, 1));
  EXPECT_EQ(Hdf5FieldWriter::reopen(path, 9.0, 4).rows(), 3u);  // and as the model's file
}

}  // namespace
}  // namespace rheochaos::io

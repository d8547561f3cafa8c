#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "io_test_support.hpp"
#include "rheochaos/io/checkpoint.hpp"

namespace rheochaos::io {
namespace {

Checkpoint sample(double t) {
  Checkpoint c;
  c.t = t;
  c.state = {t, -1.5, 2.25, 1e-300, -0.0};
  c.arrays = {{"state_derivative", {0.5, 0.25}}};
  c.parameters = {{"phi", "0.7975"}, {"sigma", "0.1"}, {"scheme", "fd2"}, {"points", "64"}};
  c.run = {{"steps", std::int64_t{1234}}, {"integrator", std::string("cvode")}, {"next_output_time", 2.5}};
  return c;
}

TEST(Checkpoint, RoundTripsEverything) {
  io_test::TempDir dir("ckpt");
  const auto path = dir / "checkpoint.h5";
  const auto written = sample(1.25);
  save_checkpoint(path, written);
  const auto read = load_checkpoint(path);
  EXPECT_EQ(read.t, 1.25);
  EXPECT_EQ(read.state, written.state);
  EXPECT_TRUE(std::signbit(read.state[4]));
  ASSERT_NE(read.array("state_derivative"), nullptr);
  EXPECT_EQ(*read.array("state_derivative"), (std::vector<double>{0.5, 0.25}));
  EXPECT_EQ(read.array("nothing"), nullptr);
  EXPECT_EQ(parameter_fingerprint(read.parameters), parameter_fingerprint(written.parameters));
  EXPECT_EQ(find_attribute(read.run, "steps"), AttributeValue(std::int64_t{1234}));
  EXPECT_EQ(find_attribute(read.run, "integrator"), AttributeValue(std::string("cvode")));
  EXPECT_EQ(find_attribute(read.run, "next_output_time"), AttributeValue(2.5));
  EXPECT_NO_THROW(require_same_parameters(read, written.parameters, path));
  // Replacing keeps exactly one file and no temporaries.
  save_checkpoint(path, sample(2.0));
  EXPECT_EQ(load_checkpoint(path).t, 2.0);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1);
}

TEST(Checkpoint, FingerprintIgnoresOrderButNotValues) {
  const Metadata a{{"phi", "0.8"}, {"sigma", "0.1"}};
  const Metadata b{{"sigma", "0.1"}, {"phi", "0.8"}};
  const Metadata c{{"phi", "0.8"}, {"sigma", "0.10000000000000001"}};
  const Metadata d{{"phi", "0.8s"}, {"igma", "0.1"}};
  EXPECT_EQ(parameter_fingerprint(a), parameter_fingerprint(b));
  EXPECT_NE(parameter_fingerprint(a), parameter_fingerprint(c));
  EXPECT_NE(parameter_fingerprint(a), parameter_fingerprint(d));
  EXPECT_EQ(parameter_fingerprint(a).size(), 16u);
}

std::string mismatch_message(const Metadata& expected) {
  try {
    require_same_parameters(sample(0.0), expected, "run/checkpoint.h5");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(Checkpoint, ADifferentParameterSetIsRejectedNamingTheParameter) {
  auto other = sample(0.0).parameters;
  other[1].second = "0.12";  // sigma
  const auto message = mismatch_message(other);
  EXPECT_NE(message.find("run/checkpoint.h5"), std::string::npos) << message;
  EXPECT_NE(message.find("sigma = 0.1 there, 0.12 here"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);

  auto extra = sample(0.0).parameters;
  extra.emplace_back("bc", "walls");
  EXPECT_NE(mismatch_message(extra).find("bc"), std::string::npos);
  auto fewer = sample(0.0).parameters;
  fewer.erase(fewer.begin());  // no phi
  EXPECT_NE(mismatch_message(fewer).find("phi"), std::string::npos);
}

TEST(Checkpoint, MissingJunkAndDamagedFilesFailNamingThePath) {
  io_test::TempDir dir("ckpt-bad");
  EXPECT_THROW((void)load_checkpoint(dir / "none.h5"), std::runtime_error);
  { std::ofstream(dir / "junk.h5") << "junk"; }
  try {
    (void)load_checkpoint(dir / "junk.h5");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.h5"), std::string::npos);
  }
  // Truncating a valid checkpoint makes it unreadable, and that is reported, not crashed on.
  const auto path = dir / "cut.h5";
  save_checkpoint(path, sample(1.0));
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  EXPECT_THROW((void)load_checkpoint(path), std::runtime_error);
}

// A writer killed (SIGKILL) at arbitrary moments while replacing the checkpoint over and over
// must always leave a complete, consistent checkpoint: state[0] == t for the t it holds.
TEST(Checkpoint, KillDuringReplaceNeverLeavesATornCheckpoint) {
  // The writer reports each completed checkpoint through a pipe; the parent waits for the first
  // (so a slow, loaded or sanitised build cannot make the test vacuous) and then kills the writer
  // after a delay that differs per trial, landing at different points of the replace sequence.
  io_test::TempDir dir("ckpt-kill");
  const auto path = dir / "checkpoint.h5";
  save_checkpoint(path, sample(0.0));
  double last_seen = 0.0;
  for (int trial = 0; trial < 12; ++trial) {
    int done[2];
    ASSERT_EQ(::pipe(done), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(done[0]);
      try {
        for (int k = 1;; ++k) {
          auto c = sample(last_seen + k);
          c.state.resize(20000, static_cast<double>(k));  // a few hundred kB
          save_checkpoint(path, c);
          const char byte = 1;
          if (::write(done[1], &byte, 1) != 1) break;
        }
      } catch (...) {
      }
      ::_exit(3);
    }
    ::close(done[1]);
    pollfd first{done[0], POLLIN, 0};
    ASSERT_EQ(::poll(&first, 1, 60'000), 1) << "the writer completed no checkpoint within 60 s";
    std::this_thread::sleep_for(std::chrono::microseconds(500 + 1700 * trial));
    ::kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ::close(done[0]);
    ASSERT_TRUE(WIFSIGNALED(status)) << "writer failed instead of being killed";
    const auto c = load_checkpoint(path);
    ASSERT_FALSE(c.state.empty());
    EXPECT_EQ(c.state[0], c.t);
    EXPECT_GT(c.t, last_seen);  // at least the reported checkpoint is there
    last_seen = c.t;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      if (entry.path() != path) std::filesystem::remove(entry.path());  // a killed writer's temporary
    }
  }
}

}  // namespace
}  // namespace rheochaos::io

// io::RunDirectory, the start/resume rules every run with files follows: a fresh start never
// overwrites a run, force starts over without stale files, a resume needs the same parameters
// (every difference named at once) and its files; a refused start creates nothing.
#include <gtest/gtest.h>

#include <fstream>

#include "io_test_support.hpp"
#include "rheochaos/io/run_directory.hpp"

using namespace rheochaos;
using io_test::TempDir;

namespace {

const std::vector<std::string> run_files{"time_series.csv", "checkpoint.h5"};
const io::Metadata parameters{{"sigma", "0.15"}, {"points", "48"}, {"scheme", "fd2"}};

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<accepted>";
}

}  // namespace

TEST(ParameterDifferences, ListsEveryDifferenceInNameOrder) {
  const io::Metadata there{{"sigma", "0.15"}, {"points", "48"}, {"rate", "0.1"}, {"b", "1"}};
  const io::Metadata here{{"sigma", "0.16"}, {"points", "64"}, {"b", "1"}, {"mode", "2"}};
  const auto d = io::parameter_differences(there, here);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0], "mode: none there, 2 here");
  EXPECT_EQ(d[1], "points = 48 there, 64 here");
  EXPECT_EQ(d[2], "rate = 0.1 there, none here");
  EXPECT_EQ(d[3], "sigma = 0.15 there, 0.16 here");
  EXPECT_TRUE(io::parameter_differences(there, there).empty());
}

TEST(RunDirectory, FreshStartRefusesADirectoryHoldingARunAndForceStartsOver) {
  TempDir tmp("rundir");
  const auto dir = tmp / "run";
  {
    const io::RunDirectory fresh(dir, io::StartMode::fresh, parameters, run_files);
    EXPECT_FALSE(std::filesystem::exists(dir)) << "nothing before create()";
    fresh.create();
    std::ofstream(fresh.file("time_series.csv")) << "t\n";
    fresh.save_checkpoint(io::Checkpoint{});
  }
  std::ofstream(dir / "notes.txt") << "mine";
  const auto message = refusal([&] { io::RunDirectory(dir, io::StartMode::fresh, parameters, run_files); });
  EXPECT_NE(message.find("already holds a run (time_series.csv, checkpoint.h5)"), std::string::npos) << message;
  const io::RunDirectory forced(dir, io::StartMode::force, parameters, run_files);
  EXPECT_TRUE(std::filesystem::exists(dir / "checkpoint.h5")) << "removed only when the run starts";
  forced.create();
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir / "time_series.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt")) << "not a run file";
  std::ofstream(tmp / "a-file") << "x";
  EXPECT_NE(refusal([&] { io::RunDirectory(tmp / "a-file", io::StartMode::fresh, parameters, run_files); })
                .find("not a directory"),
            std::string::npos);
}

TEST(RunDirectory, ResumeNeedsTheSameParametersAndTheFiles) {
  TempDir tmp("rundir-resume");
  const auto dir = tmp / "run";
  const io::RunDirectory first(dir, io::StartMode::fresh, parameters, run_files);
  first.create();
  io::Checkpoint c;
  c.t = 4.0;
  c.state = {1.0, 2.0};
  first.save_checkpoint(c);
  EXPECT_NE(refusal([&] { io::RunDirectory(dir, io::StartMode::resume, parameters, run_files, {"time_series.csv"}); })
                .find("time_series.csv' is missing"),
            std::string::npos);
  std::ofstream(dir / "time_series.csv") << "t\n";
  const io::RunDirectory resumed(dir, io::StartMode::resume, parameters, run_files, {"time_series.csv"});
  ASSERT_TRUE(resumed.checkpoint());
  EXPECT_EQ(resumed.checkpoint()->t, 4.0);
  EXPECT_EQ(resumed.checkpoint()->state, c.state);
  resumed.create();
  EXPECT_TRUE(std::filesystem::exists(dir / "time_series.csv")) << "a resume keeps the files";

  const io::Metadata other{{"sigma", "0.16"}, {"points", "64"}, {"scheme", "fd2"}};
  try {
    io::RunDirectory(dir, io::StartMode::resume, other, run_files);
    ADD_FAILURE() << "accepted another run's checkpoint";
  } catch (const io::DifferentRunError& e) {
    EXPECT_NE(std::string(e.what()).find("points = 48 there, 64 here; sigma = 0.15 there, 0.16 here"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NE(refusal([&] { io::RunDirectory(tmp / "none", io::StartMode::resume, parameters, run_files); })
                .find("cannot resume"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(tmp / "none"));
  EXPECT_NE(refusal([&] { io::RunDirectory({}, io::StartMode::resume, parameters, run_files); }).find("directory"),
            std::string::npos);
}

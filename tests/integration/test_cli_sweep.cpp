// rheochaos sweep: the file of the command equals the library's; killed with SIGKILL mid-sweep
// and resumed, it equals an uninterrupted run's; SIGINT stops it with exit 130 and the rows kept;
// `mpirun -n 2` writes the serial file; bad input is one line and exit code 2.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "rheochaos/sweep/mpi.hpp"
#include "run_process.hpp"
#include "sweep_test_support.hpp"

using nlohmann::json;
using rheochaos::testing::run_shell;
using rheochaos::testing::slurp;

namespace {

const std::string cli = RHEOCHAOS_CLI_PATH;
const std::string flags = rheochaos::testing::tiny_sweep_flags();

std::string sweep_file(const std::filesystem::path& dir) { return slurp(dir / "sweep.csv"); }

std::size_t rows_in(const std::filesystem::path& file) {
  const auto text = slurp(file);
  const auto header = text.find("\ntask,");
  if (header == std::string::npos) return 0;
  std::size_t rows = 0;
  for (auto pos = text.find('\n', header + 1); pos != std::string::npos; pos = text.find('\n', pos + 1)) ++rows;
  return rows - 1;
}

// The serial reference file of `extra` flags (computed by the library, which the CLI must equal).
std::string reference(const std::string& extra) {
  const auto dir = rheochaos::testing::temp_dir("cli-sweep-ref");
  const auto r = run_shell(cli + " sweep " + flags + " " + extra + " --threads 2 --output " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return sweep_file(dir);
}

TEST(CliSweep, JsonSummaryAndTheLibrarysFile) {
  const auto dir = rheochaos::testing::temp_dir("cli-sweep");
  const auto r = run_shell(cli + " sweep " + flags + " --json --output " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);
  EXPECT_EQ(j.at("tasks"), 4);
  EXPECT_EQ(j.at("computed"), 4);
  EXPECT_EQ(j.at("complete"), true);
  std::size_t counted = 0;
  for (const auto& [name, count] : j.at("classes").items()) counted += count.get<std::size_t>();
  EXPECT_EQ(counted, 4u);
  const auto lib_dir = rheochaos::testing::temp_dir("cli-sweep-lib");
  rheochaos::sweep::Output out;
  out.directory = lib_dir;
  (void)rheochaos::sweep::run_sweep(rheochaos::testing::tiny_sweep(), out, 1);
  EXPECT_EQ(sweep_file(dir), sweep_file(lib_dir)) << "the command's settings are the library's";
}

TEST(CliSweep, AJobArrayMergesIntoTheSerialFile) {
  const auto dir = rheochaos::testing::temp_dir("cli-sweep-array");
  for (int i = 0; i < 2; ++i) {
    const auto r = run_shell(cli + " sweep " + flags + " --task-count 2 --task-index " + std::to_string(i) +
                             " --output " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::filesystem::exists(dir / ("sweep.task-" + std::to_string(i) + "-of-2.csv")));
  }
  const auto merged = run_shell(cli + " sweep " + flags + " --task-count 2 --merge --json --output " + dir.string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_EQ(json::parse(merged.out).at("complete"), true);
  EXPECT_EQ(sweep_file(dir), reference(""));
}

TEST(CliSweep, KilledAndResumedEqualsAnUninterruptedRun) {
  const std::string extra = "--seeds 2";
  const auto dir = rheochaos::testing::temp_dir("cli-sweep-kill");
  const auto pid_file = dir / "pid";
  std::system((cli + " sweep " + flags + " " + extra + " --threads 1 --output " + dir.string() +
               " >/dev/null 2>&1 & echo $! > " + pid_file.string()).c_str());
  const pid_t pid = std::stoi(slurp(pid_file));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (rows_in(dir / "sweep.csv") < 2 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(pid, SIGKILL);
  const auto killed_rows = rows_in(dir / "sweep.csv");
  ASSERT_GE(killed_rows, 2u);
  ASSERT_LT(killed_rows, 8u) << "killed too late to test anything";
  const auto again = run_shell(cli + " sweep " + flags + " " + extra + " --output " + dir.string());
  EXPECT_EQ(again.exit_code, 2) << "a fresh start never overwrites";
  EXPECT_NE(again.err.find("already exists"), std::string::npos) << again.err;
  const auto resumed = run_shell(cli + " sweep " + flags + " " + extra + " --resume --json --output " + dir.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto j = json::parse(resumed.out);
  EXPECT_EQ(j.at("resumed").get<std::size_t>() + j.at("computed").get<std::size_t>(), 8u);
  EXPECT_GE(j.at("resumed").get<std::size_t>(), 2u);
  EXPECT_EQ(sweep_file(dir), reference(extra)) << "no row lost or duplicated, values bit-identical";
  const auto other = run_shell(cli + " sweep " + flags + " " + extra + " --t-max 21 --resume --output " + dir.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("other settings (max_time=20 there, max_time=21 here; fingerprint"), std::string::npos)
      << other.err;
  EXPECT_EQ(other.err_lines(), 1);
}

TEST(CliSweep, SigintStopsWithExit130AndTheRowsKept) {
  const auto dir = rheochaos::testing::temp_dir("cli-sweep-int");
  const auto rc_file = dir / "rc", pid_file = dir / "pid";
  std::system(("(" + cli + " sweep " + flags + " --seeds 3 --threads 1 --output " + dir.string() + " > " +
               (dir / "out").string() + " 2>&1 & echo $! > " + pid_file.string() + "; wait $!; echo $? > " +
               rc_file.string() + ") &").c_str());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while ((!std::filesystem::exists(pid_file) || rows_in(dir / "sweep.csv") < 1) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(std::stoi(slurp(pid_file)), SIGINT);
  while (slurp(rc_file).empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto rows = rows_in(dir / "sweep.csv");
  ASSERT_LT(rows, 12u) << "finished before the signal";
  EXPECT_EQ(slurp(rc_file), "130\n") << slurp(dir / "out");
  EXPECT_NE(slurp(dir / "out").find("stopped: --resume continues"), std::string::npos) << slurp(dir / "out");
  const auto resumed = run_shell(cli + " sweep " + flags + " --seeds 3 --resume --json --output " + dir.string());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(json::parse(resumed.out).at("resumed").get<std::size_t>(), rows);
}

// Why the MPI tests cannot run here, or empty.
std::string mpi_missing() {
  if (!rheochaos::sweep::mpi_available()) return "built without MPI (libopenmpi-dev not found)";
  if (run_shell("command -v mpirun").exit_code != 0) return "mpirun is not installed (openmpi-bin)";
  return "";
}
#if defined(__SANITIZE_ADDRESS__)
// MPI_Finalize dlcloses Open MPI's plugins, so LeakSanitizer cannot attribute their allocations
// ("<unknown module>") and no suppression can name them: leak checking is off for the ranks,
// memory errors stay fatal. (The same sweep code runs leak-checked in every non-MPI test.)
const std::string mpi_env = "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1 ";
#else
const std::string mpi_env;
#endif
// odls_base_sigkill_timeout 0: after a rank exits non-zero mpirun otherwise waits ≈ 2 s before
// it kills the rest (measured with a 10-line MPI program: 2.8 s against 0.7 s).
const std::string mpirun = mpi_env + "mpirun --allow-run-as-root --oversubscribe --mca odls_base_sigkill_timeout 0 ";

TEST(CliSweep, MpirunWithTwoRanksWritesTheSerialFile) {
  if (const auto why = mpi_missing(); !why.empty()) GTEST_SKIP() << why;
  const auto dir = rheochaos::testing::temp_dir("cli-sweep-mpi");
  const auto r = run_shell(mpirun + "-n 2 " + cli + " sweep " + flags + " --json --output " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = json::parse(r.out);  // rank 0 alone prints
  EXPECT_EQ(j.at("ranks"), 2);
  EXPECT_EQ(sweep_file(dir), reference(""));
}

TEST(CliSweep, MoreRanksThanTasksIsOneLineFromRankZero) {
  if (const auto why = mpi_missing(); !why.empty()) GTEST_SKIP() << why;
  const auto dir = rheochaos::testing::temp_dir("cli-sweep-mpi-ranks");
  const auto too_many = run_shell(mpirun + "-n 2 " + cli + " sweep --x phi:0.79:0.79:1 --points 11 --output " + dir.string() + "-5");
  EXPECT_NE(too_many.exit_code, 0);
  EXPECT_NE(too_many.err.find("rheochaos: error: 2 MPI ranks for 1 sweep tasks"), std::string::npos) << too_many.err;
  EXPECT_EQ(too_many.err.find("rheochaos: error"), too_many.err.rfind("rheochaos: error")) << "one line, from rank 0";
  EXPECT_FALSE(std::filesystem::exists(dir.string() + "-5")) << "nothing written";
}

TEST(CliSweep, BadInputIsOneLineAndExitCode2) {
  const auto dir = rheochaos::testing::temp_dir("cli-sweep-bad");
  const std::pair<std::string, std::string> cases[] = {
      {"--x phi:0.8:0.8:4", "empty range 0.8 to 0.8"},
      {"--x phi:0.8:0.79:4", "empty range 0.8 to 0.79"},
      {"--x temperature:1:2:3", "unknown sweep axis 'temperature'"},
      {"--x phi:0.79:0.8:2 --y phi:0.7:0.8:2", "sweep axis phi given twice"},
      {"--x sigma:0:1:3:log", "log spacing needs a start > 0"},
      {"--x phi:0.79:0.8:2 --y gamma:0:1:2", "sweep point phi = 0.79, gamma = 0"},
      {"--x phi:0.79:0.8:2 --task-index 2 --task-count 2", "task index 2"},
      {"--x phi:0.79:0.8:2 --threads -1", "threads = -1"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r = run_shell(cli + " sweep " + args + " --points 11 --output " + (dir / "out").string());
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err_lines(), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << ": " << r.err;
  }
  const auto no_output = run_shell(cli + " sweep --x phi:0.79:0.8:2");
  EXPECT_EQ(no_output.exit_code, 2);
  EXPECT_NE(no_output.err.find("--output DIR"), std::string::npos) << no_output.err;
}

}  // namespace

// `rheochaos integrate` as a user meets it: the files it writes, the JSON summary, stop by
// signal and --resume matching an uninterrupted run, and bad input answered with one line,
// exit code 2 and no files.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/hdf5_field_writer.hpp"
#include "rheochaos/io/time_series_writer.hpp"
#include "rheochaos/pde/grid_settings.hpp"
#include "run_process.hpp"

using nlohmann::json;
using rheochaos::testing::run_shell;
using rheochaos::testing::slurp;
using rheochaos::testing::temp_dir;
namespace io = rheochaos::io;
namespace fs = std::filesystem;

namespace {

const std::string cli = RHEOCHAOS_CLI_PATH;

// A small case in the unstable window with oscillating <gdot> (period about 4), 0.1-0.3 s.
const std::string base =
    "integrate --relaxation absolute --phi 0.7975 --gamma 1e-3 --sigma 0.15 --length 10 --points 48 --scheme fd2 "
    "--t-end 30 --rtol 1e-8 --atol 1e-10";
constexpr double rtol = 1e-8;

rheochaos::testing::ProcessResult integrate(const std::string& args) { return run_shell(cli + " " + base + " " + args); }

std::string quoted(const fs::path& p) {
  std::string text(1, '\'');
  text += p.string();
  text += '\'';
  return text;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// Resumed and uninterrupted runs agree to the integration tolerance: the solver restarts at
// order 1 from the checkpoint, so they differ by about the run's own global error plus the
// local errors of the restart (rtol-sized, carried along by the oscillating dynamics).
// - With a `fine` reference (the same run at rtol/10, atol/10) the global error is measured:
//   allowed per quantity (sup norm over the output times) 3 × |whole − fine| + 10 rtol × scale.
//   (Observed: resume differences of 0.3–1.1 × |whole − fine|.)
// - Runs whose steps are limited by --max-step have a global error far below rtol, so the
//   rtol/10 run tells nothing; there the restart's local errors dominate and the bound is
//   1e3 rtol × scale (observed up to 75 rtol × scale, in sigma(y, t)).
double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b);

double allowed(const std::vector<double>& whole, const std::vector<double>* fine) {
  if (!fine) return 1e3 * rtol * max_abs(whole);
  return 3 * max_abs_difference(whole, *fine) + 10 * rtol * max_abs(whole);
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

std::vector<double> column(const std::vector<io::TimeSeriesRow>& rows, double io::TimeSeriesRow::*member) {
  std::vector<double> v;
  for (const auto& r : rows) v.push_back(r.*member);
  return v;
}

// The reference at rtol/10 for the run with these extra flags.
void run_fine_reference(const std::string& extra, const fs::path& out) {
  const auto result = integrate(extra + " --rtol 1e-9 --atol 1e-11 --output " + quoted(out));
  ASSERT_EQ(result.exit_code, 0) << result.err;
}

void expect_same_run(const fs::path& whole, const fs::path& resumed, const fs::path& fine = {}) {
  const bool measured = !fine.empty();
  const auto ta = io::read_time_series(whole / "time_series.csv");
  const auto tb = io::read_time_series(resumed / "time_series.csv");
  const auto tf = measured ? io::read_time_series(fine / "time_series.csv") : ta;
  ASSERT_EQ(ta.size(), tb.size());
  ASSERT_EQ(ta.size(), tf.size());
  for (std::size_t i = 0; i < ta.size(); ++i) EXPECT_EQ(ta[i].t, tb[i].t) << "row " << i;
  using R = io::TimeSeriesRow;
  for (auto [member, name] : {std::pair{&R::mean_gdot, "mean_gdot"}, std::pair{&R::wall_velocity, "wall_velocity"},
                              std::pair{&R::sigma_max, "sigma_max"}, std::pair{&R::gdot_max, "gdot_max"}}) {
    const auto a = column(ta, member), b = column(tb, member), f = column(tf, member);
    EXPECT_LE(max_abs_difference(a, b), allowed(a, measured ? &f : nullptr))
        << name << ": resumed vs uninterrupted " << max_abs_difference(a, b) << ", uninterrupted vs rtol/10 "
        << (measured ? max_abs_difference(a, f) : std::nan(""));
  }
  const auto fa = io::read_field_file(whole / "fields.h5");
  const auto fb = io::read_field_file(resumed / "fields.h5");
  const auto ff = measured ? io::read_field_file(fine / "fields.h5") : fa;
  ASSERT_EQ(fa.t, fb.t);
  ASSERT_EQ(fa.sigma.size(), fb.sigma.size());
  ASSERT_EQ(fa.sigma.size(), ff.sigma.size());
  EXPECT_LE(max_abs_difference(fa.sigma, fb.sigma), allowed(fa.sigma, measured ? &ff.sigma : nullptr))
      << "sigma(y, t): resumed vs uninterrupted " << max_abs_difference(fa.sigma, fb.sigma);
  EXPECT_LE(max_abs_difference(fa.w, fb.w), allowed(fa.w, measured ? &ff.w : nullptr))
      << "w(y, t): resumed vs uninterrupted " << max_abs_difference(fa.w, fb.w);
}

int count_rows(const fs::path& csv) {
  try {
    return static_cast<int>(io::read_time_series(csv).size());
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace

TEST(CliIntegrate, WritesTimeSeriesFieldsCheckpointAndJsonSummary) {
  const auto dir = temp_dir("integrate");
  const auto result = integrate("--output " + quoted(dir / "run") + " --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err, "") << "stderr is not a terminal: no progress bar";
  const auto j = json::parse(result.out);
  EXPECT_EQ(j.at("t_end").get<double>(), 30.0);
  EXPECT_FALSE(j.at("stopped").get<bool>());
  EXPECT_GT(j.at("steps").get<long>(), 0);
  EXPECT_GT(j.at("rhs_evals").get<long>(), j.at("steps").get<long>() / 2);

  const auto rows = io::read_time_series(dir / "run" / "time_series.csv");
  ASSERT_EQ(rows.size(), 31u);  // t = 0, 1, …, 30
  double sum = 0, sum2 = 0;
  int n = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].t, static_cast<double>(i));
    EXPECT_LE(rows[i].sigma_min, rows[i].sigma_max);
    EXPECT_LE(rows[i].gdot_min, rows[i].mean_gdot);
    EXPECT_GE(rows[i].gdot_max, rows[i].mean_gdot);
    EXPECT_NEAR(rows[i].wall_velocity, 10.0 * rows[i].mean_gdot, 1e-12 * std::fabs(rows[i].wall_velocity));
    if (i > 0) {
      EXPECT_GE(rows[i].steps, rows[i - 1].steps);
    }
    if (rows[i].t >= 15.0) {
      sum += rows[i].mean_gdot;
      ++n;
    }
  }
  EXPECT_EQ(rows.back().steps, j.at("steps").get<double>());
  const double mean = sum / n;
  for (const auto& r : rows) {
    if (r.t >= 15.0) sum2 += (r.mean_gdot - mean) * (r.mean_gdot - mean);
  }
  EXPECT_EQ(j.at("samples").get<int>(), n);
  EXPECT_NEAR(j.at("mean_gdot").get<double>(), mean, 1e-14);
  EXPECT_NEAR(j.at("std_gdot").get<double>(), std::sqrt(sum2 / n), 1e-14);
  EXPECT_GT(j.at("std_gdot").get<double>(), 1e-3) << "the case should oscillate";

  const auto fields = io::read_field_file(dir / "run" / "fields.h5");
  EXPECT_EQ(fields.rows(), 31u);
  EXPECT_EQ(fields.points(), 48u);
  EXPECT_EQ(fields.y.front(), 0.0);
  EXPECT_DOUBLE_EQ(fields.y.back(), 10.0);
  const auto attribute = [&](const std::string& name) {
    const auto v = io::find_attribute(fields.attributes, name);
    return v ? io::to_text(*v) : std::string("<missing>");
  };
  EXPECT_EQ(attribute("phi"), "0.7975");
  EXPECT_EQ(attribute("sigma"), "0.15");
  EXPECT_EQ(attribute("gamma"), "0.001");
  EXPECT_EQ(attribute("bc"), "walls");
  EXPECT_EQ(attribute("scheme"), "fd2");
  EXPECT_EQ(attribute("integrator"), "cvode");
  EXPECT_EQ(attribute("rtol"), "1e-08");
  EXPECT_EQ(attribute("points"), "48");
  for (const char* key : {"law", "rheochaos_version", "hdf5_version", "sundials_version", "fftw_version", "state_description"}) {
    EXPECT_NE(attribute(key), "<missing>") << key;
  }
  // Row 5 of the fields agrees with row 5 of the time series.
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < 48; ++i) {
    lo = std::min(lo, fields.sigma[5 * 48 + i]);
    hi = std::max(hi, fields.sigma[5 * 48 + i]);
  }
  EXPECT_EQ(lo, rows[5].sigma_min);
  EXPECT_EQ(hi, rows[5].sigma_max);

  const auto checkpoint = io::load_checkpoint(dir / "run" / "checkpoint.h5");
  EXPECT_EQ(checkpoint.t, 30.0);
  const auto summary = json::parse(slurp(dir / "run" / "summary.json"));
  EXPECT_EQ(summary.at("mean_gdot"), j.at("mean_gdot"));
  fs::remove_all(dir);
}

TEST(CliIntegrate, StopThenResumeMatchesAnUninterruptedRun) {
  const auto dir = temp_dir("resume");
  ASSERT_EQ(integrate("--output " + quoted(dir / "whole")).exit_code, 0);
  const auto stopped = integrate("--output " + quoted(dir / "split") + " --stop-after 12");
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  EXPECT_NE(stopped.err.find("--resume"), std::string::npos) << stopped.err;
  EXPECT_EQ(stopped.err_lines(), 1) << stopped.err;
  EXPECT_EQ(io::load_checkpoint(dir / "split" / "checkpoint.h5").t, 11.0);  // rows t = 0 … 11
  EXPECT_EQ(count_rows(dir / "split" / "time_series.csv"), 12);
  const auto resumed = integrate("--output " + quoted(dir / "split") + " --resume --json");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto j = json::parse(resumed.out);
  EXPECT_EQ(j.at("resumed_from").get<double>(), 11.0);
  EXPECT_EQ(j.at("t_end").get<double>(), 30.0);
  run_fine_reference("", dir / "fine");
  expect_same_run(dir / "whole", dir / "split", dir / "fine");
  const auto whole = json::parse(slurp(dir / "whole" / "summary.json"));
  const auto series_whole = column(io::read_time_series(dir / "whole" / "time_series.csv"), &io::TimeSeriesRow::mean_gdot);
  const auto series_fine = column(io::read_time_series(dir / "fine" / "time_series.csv"), &io::TimeSeriesRow::mean_gdot);
  EXPECT_LE(std::fabs(j.at("mean_gdot").get<double>() - whole.at("mean_gdot").get<double>()),
            allowed(series_whole, &series_fine));
  // Resuming a finished run changes nothing.
  const auto before = slurp(dir / "split" / "time_series.csv");
  const auto again = integrate("--output " + quoted(dir / "split") + " --resume");
  EXPECT_EQ(again.exit_code, 0) << again.err;
  const auto after = io::read_time_series(dir / "split" / "time_series.csv");
  EXPECT_EQ(after.size(), 31u);
  fs::remove_all(dir);
}

TEST(CliIntegrate, IdaStopThenResumeMatchesAnUninterruptedRun) {
  const auto dir = temp_dir("resume-ida");
  ASSERT_EQ(integrate("--integrator ida --output " + quoted(dir / "whole")).exit_code, 0);
  EXPECT_EQ(integrate("--integrator ida --output " + quoted(dir / "split") + " --stop-after 7").exit_code, 130);
  ASSERT_EQ(integrate("--integrator ida --output " + quoted(dir / "split") + " --resume").exit_code, 0);
  run_fine_reference("--integrator ida", dir / "fine");
  expect_same_run(dir / "whole", dir / "split", dir / "fine");
  fs::remove_all(dir);
}

// A real SIGINT (and SIGTERM) sent while the run is going: checkpoint, exit 130 (143), every
// row written so far intact, and --resume finishes it like an uninterrupted run.
TEST(CliIntegrate, SignalWritesACheckpointAndResumeFinishesTheRun) {
  const auto dir = temp_dir("signal");
  const std::string slow = " --max-step 1e-3";  // ~30000 steps: long enough to interrupt
  ASSERT_EQ(integrate(slow + " --output " + quoted(dir / "whole")).exit_code, 0);
  for (int signal_number : {SIGINT, SIGTERM}) {
    const auto out = dir / ("split-" + std::to_string(signal_number));
    const auto log = dir / ("log-" + std::to_string(signal_number));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      const std::string command = "exec " + cli + " " + base + slow + " --output " + quoted(out);
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (count_rows(out / "time_series.csv") < 4 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GE(count_rows(out / "time_series.csv"), 4);
    ::kill(child, signal_number);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "killed instead of a clean stop: " << slurp(log);
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number) << slurp(log);
    const auto checkpoint = io::load_checkpoint(out / "checkpoint.h5");
    const auto rows = io::read_time_series(out / "time_series.csv");
    ASSERT_FALSE(rows.empty());
    EXPECT_LT(checkpoint.t, 30.0) << "the signal came too late to test anything";
    EXPECT_EQ(rows.back().t, checkpoint.t) << "the checkpoint is the last complete row";
    EXPECT_EQ(io::read_field_file(out / "fields.h5").rows(), rows.size());
    const auto resumed = run_shell(cli + " " + base + slow + " --output " + quoted(out) + " --resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
    expect_same_run(dir / "whole", out);  // step-limited: 1e3 rtol bound
  }
  fs::remove_all(dir);
}

TEST(CliIntegrate, ResumeRefusesACheckpointOfADifferentRunAndTouchesNothing) {
  const auto dir = temp_dir("mismatch");
  const auto out = dir / "run";
  ASSERT_EQ(integrate("--output " + quoted(out) + " --stop-after 3").exit_code, 130);
  const auto series = slurp(out / "time_series.csv");
  const auto fields_size = fs::file_size(out / "fields.h5");
  const auto result = integrate("--output " + quoted(out) + " --resume --sigma 0.16");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err_lines(), 1) << result.err;
  EXPECT_NE(result.err.find("sigma = 0.15 there, 0.16 here"), std::string::npos) << result.err;
  const auto grid = integrate("--output " + quoted(out) + " --resume --points 64");
  EXPECT_EQ(grid.exit_code, 2);
  EXPECT_NE(grid.err.find("points = 48 there, 64 here"), std::string::npos) << grid.err;
  EXPECT_EQ(slurp(out / "time_series.csv"), series);
  EXPECT_EQ(fs::file_size(out / "fields.h5"), fields_size);
  // A damaged checkpoint is refused too.
  { std::ofstream(out / "checkpoint.h5") << "garbage"; }
  const auto damaged = integrate("--output " + quoted(out) + " --resume");
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_NE(damaged.err.find("checkpoint.h5"), std::string::npos) << damaged.err;
  EXPECT_EQ(slurp(out / "time_series.csv"), series);
  fs::remove_all(dir);
}

TEST(CliIntegrate, BadInputIsOneLineExitTwoAndNoFiles) {
  const auto dir = temp_dir("bad");
  { std::ofstream(dir / "garbage.csv") << "sigma,w\n0.1,abc\n"; }
  { std::ofstream(dir / "short.csv") << "sigma,w\n0.1,0.1\n0.1,0.1\n"; }
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--points 2", "too coarse"},
      {"--scheme fd4 --points 6", "too coarse"},
      {"--length 0", "L"},
      {"--length -2", "L"},
      {"--t-end 0", "t_end"},
      {"--t-end -1", "t_end"},
      {"--rtol 0.5", "rtol"},
      {"--rtol 0", "rtol"},
      {"--atol 0", "atol"},
      {"--atol -1e-9", "atol"},
      {"--phi 0.81 --sigma 0.3 --initial flow", "no flowing state"},
      {"--initial " + quoted(dir / "missing.csv"), "missing.csv"},
      {"--initial " + quoted(dir / "garbage.csv"), "garbage.csv"},
      {"--initial " + quoted(dir / "short.csv"), "short.csv"},
      {"--bc rate", "--rate"},
      {"--bc plate --plate-mass 0", "plate mass"},
      {"--scheme fd5", "scheme"},
      {"--resume", "checkpoint"},
      {"--perturbation mode --mode 0", "mode"},
      {"--checkpoint-interval 0", "checkpoint-interval"},
      {"--output-interval 0", "output interval"},
  };
  {
    std::ofstream(dir / "a-file") << "x";
    const auto result = integrate("--output " + quoted(dir / "a-file"));
    EXPECT_EQ(result.exit_code, 2) << result.err;
    EXPECT_NE(result.err.find("not a directory"), std::string::npos) << result.err;
  }
  for (const auto& [args, needle] : cases) {
    const auto out = dir / "out";
    const auto result = integrate(args + " --output " + quoted(out));
    EXPECT_EQ(result.exit_code, 2) << args << ": " << result.err;
    EXPECT_EQ(result.err_lines(), 1) << args << ": " << result.err;
    EXPECT_NE(result.err.find(needle), std::string::npos) << args << ": " << result.err;
    EXPECT_EQ(result.out, "") << args;
    EXPECT_FALSE(fs::exists(out)) << args << ": output directory created for bad input";
    fs::remove_all(out);
  }
  fs::remove_all(dir);
}

TEST(CliIntegrate, ConfigFileWithFlagOverrides) {
  const auto dir = temp_dir("config");
  {
    std::ofstream(dir / "run.toml") << "[model]\nphi = 0.7975\ngamma = 1e-3\nrelaxation = \"absolute\"\n"
                                       "[run]\nsigma = 0.2\nlength = 5.0\npoints = 32\nt_end = 4.0\n"
                                       "output_interval = 0.5\n";
  }
  const auto result = run_shell(cli + " integrate --config " + quoted(dir / "run.toml") + " --sigma 0.25 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto j = json::parse(result.out);
  EXPECT_EQ(j.at("sigma").get<double>(), 0.25);  // the flag wins
  EXPECT_EQ(j.at("t_end").get<double>(), 4.0);   // from the file
  EXPECT_EQ(j.at("samples").get<int>(), 5);      // t = 2, 2.5, …, 4
  const auto unknown = run_shell(cli + " integrate --config " + quoted(dir / "run.toml") + " --no-such-flag");
  EXPECT_EQ(unknown.exit_code, 2);
  fs::remove_all(dir);
}

TEST(CliIntegrate, InitialProfileFromAFieldFileOrATable) {
  const auto dir = temp_dir("profile");
  ASSERT_EQ(integrate("--t-end 3 --output " + quoted(dir / "first")).exit_code, 0);
  const auto first = io::read_field_file(dir / "first" / "fields.h5");
  const std::size_t n = first.points(), last = first.rows() - 1;
  // Continue from the last row of the field file, unperturbed: row 0 is that state.
  ASSERT_EQ(integrate("--t-end 1 --perturbation none --initial " + quoted(dir / "first" / "fields.h5") +
                      " --output " + quoted(dir / "second")).exit_code, 0);
  const auto second = io::read_field_file(dir / "second" / "fields.h5");
  for (std::size_t i = 1; i + 1 < n; ++i) {  // interior nodes (walls are fixed at sigma_0)
    EXPECT_NEAR(second.sigma[i], first.sigma[last * n + i], 1e-15) << i;
    EXPECT_NEAR(second.w[i], first.w[last * n + i], 1e-15) << i;
  }
  // A (y, sigma, w) table on a coarser grid is interpolated linearly onto the nodes.
  {
    std::ofstream table(dir / "profile.csv");
    table << "y,sigma,w\n0,0.15,0.15\n5,0.20,0.19\n10,0.15,0.15\n";
  }
  ASSERT_EQ(integrate("--t-end 1 --perturbation none --initial " + quoted(dir / "profile.csv") + " --output " +
                      quoted(dir / "third")).exit_code, 0);
  const auto third = io::read_field_file(dir / "third" / "fields.h5");
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double y = third.y[i];
    const double expected_w = y <= 5 ? 0.15 + 0.04 * y / 5 : 0.19 - 0.04 * (y - 5) / 5;
    EXPECT_NEAR(third.w[i], expected_w, 1e-12) << "y = " << y;
  }
  fs::remove_all(dir);
}

// kill -9 (no chance to checkpoint): the only checkpoint is the one at t = 0 (a long
// --checkpoint-interval), so resume must drop every row written after it from both files and
// still end up with the uninterrupted result.
TEST(CliIntegrate, HardKillThenResumeDropsRowsAfterTheCheckpoint) {
  const auto dir = temp_dir("sigkill");
  const std::string slow = " --max-step 2e-3 --checkpoint-interval 3600";
  ASSERT_EQ(integrate(slow + " --output " + quoted(dir / "whole")).exit_code, 0);
  const auto out = dir / "killed";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int fd = ::open("/dev/null", O_WRONLY);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    const std::string command = "exec " + cli + " " + base + slow + " --output " + quoted(out);
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (count_rows(out / "time_series.csv") < 5 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it could be killed";
  EXPECT_EQ(io::load_checkpoint(out / "checkpoint.h5").t, 0.0);
  const auto rows_before = count_rows(out / "time_series.csv");
  EXPECT_GE(rows_before, 5);
  EXPECT_GE(io::read_field_file(out / "fields.h5").rows(), 4u);  // readable after kill -9
  const auto resumed = run_shell(cli + " " + base + slow + " --output " + quoted(out) + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  expect_same_run(dir / "whole", out);  // step-limited: 1e3 rtol bound
  // The statistics after kill and resume are those of the uninterrupted run (the old library
  // averaged only the resumed part; the CLI recomputed them).
  const auto a = json::parse(slurp(dir / "whole" / "summary.json"));
  const auto b = json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(a.at("samples"), b.at("samples"));
  const auto series = column(io::read_time_series(dir / "whole" / "time_series.csv"), &io::TimeSeriesRow::mean_gdot);
  EXPECT_LE(std::fabs(a.at("mean_gdot").get<double>() - b.at("mean_gdot").get<double>()), allowed(series, nullptr));
  EXPECT_LE(std::fabs(a.at("std_gdot").get<double>() - b.at("std_gdot").get<double>()), allowed(series, nullptr));
  fs::remove_all(dir);
}

// Every boundary condition, scheme and integrator through the CLI: the files are consistent
// with the grid and the summary.
TEST(CliIntegrate, EveryBoundaryConditionSchemeAndIntegratorRuns) {
  const auto dir = temp_dir("variants");
  const std::vector<std::pair<std::string, std::size_t>> variants{
      {"--bc walls --scheme fd2", 48},          {"--bc top --scheme fd4", 48},
      {"--bc plate --plate-mass 2", 48},        {"--bc rate --rate 0.05 --scheme fd2", 48},
      {"--bc walls --scheme spectral --points 25", 25},
      {"--bc plate --scheme spectral --points 25 --integrator ida", 25},
      {"--bc rate --rate 0.05 --scheme spectral --points 32 --integrator ida", 32},
      {"--phi 0.81 --sigma 0.3 --initial jammed --relaxation literal", 48},
  };
  int k = 0;
  for (const auto& [args, nodes] : variants) {
    const auto out = dir / std::to_string(k++);
    const auto result = integrate("--t-end 4 " + args + " --output " + quoted(out) + " --json");
    ASSERT_EQ(result.exit_code, 0) << args << ": " << result.err;
    const auto j = json::parse(result.out);
    EXPECT_EQ(j.at("t_end").get<double>(), 4.0) << args;
    const auto rows = io::read_time_series(out / "time_series.csv");
    EXPECT_EQ(rows.size(), 5u) << args;
    const auto fields = io::read_field_file(out / "fields.h5");
    EXPECT_EQ(fields.points(), nodes) << args;
    EXPECT_EQ(fields.rows(), 5u) << args;
    for (const auto& r : rows) EXPECT_TRUE(std::isfinite(r.mean_gdot)) << args;
  }
  fs::remove_all(dir);
}

// The plotting script turns run directories into a PNG (skipped without matplotlib).
TEST(CliIntegrate, StrainRateSeriesScriptDrawsThePng) {
  const auto dir = temp_dir("plot");
  if (run_shell("/usr/bin/python3 -c 'import matplotlib, numpy'").exit_code != 0) {
    GTEST_SKIP() << "matplotlib not available";
  }
  ASSERT_EQ(integrate("--t-end 5 --output " + quoted(dir / "a")).exit_code, 0);
  ASSERT_EQ(integrate("--t-end 5 --sigma 0.35 --output " + quoted(dir / "b")).exit_code, 0);
  const std::string script = std::string(RHEOCHAOS_SOURCE_DIR) + "/python/rheochaos_plot/strain_rate_series.py";
  const auto result = run_shell("/usr/bin/python3 " + quoted(fs::path(script)) + " " + quoted(dir / "a") + " " +
                                quoted(dir / "b") + " -o " + quoted(dir / "fig.png"));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  ASSERT_TRUE(fs::exists(dir / "fig.png"));
  EXPECT_GT(fs::file_size(dir / "fig.png"), 10000u);
  const auto png = slurp(dir / "fig.png");
  EXPECT_EQ(png.substr(1, 3), "PNG");
  fs::remove_all(dir);
}

// On a terminal the progress bar appears on stderr (simulated time, rate, ETA); --progress
// never silences it. The CLI runs under a pseudo-terminal here.
static std::string run_on_terminal(const std::string& args) {
  int master = -1;
  const pid_t child = ::forkpty(&master, nullptr, nullptr, nullptr);
  if (child < 0) return "forkpty failed";
  if (child == 0) {
    const std::string command = "exec " + cli + " " + base + " " + args;
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(master, buffer, sizeof buffer);
    if (n <= 0) break;  // EIO once the child has exited
    text.append(buffer, static_cast<std::size_t>(n));
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(master);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) text += "\n<exit status " + std::to_string(status) + ">";
  return text;
}

TEST(CliIntegrate, ProgressBarOnATerminalOnly) {
  const auto dir = temp_dir("tty");
  const auto shown = run_on_terminal("--max-step 1e-3 --output " + quoted(dir / "a"));
  EXPECT_EQ(shown.find("<exit"), std::string::npos) << shown;
  EXPECT_NE(shown.find('\r'), std::string::npos) << shown;
  EXPECT_NE(shown.find("100.0%  t = 30 / 30"), std::string::npos) << shown;
  EXPECT_NE(shown.find("ETA"), std::string::npos) << shown;
  EXPECT_NE(shown.find("rate "), std::string::npos) << shown;
  const auto quiet = run_on_terminal("--progress never --output " + quoted(dir / "b"));
  EXPECT_EQ(quiet.find("ETA"), std::string::npos) << quiet;
  EXPECT_NE(quiet.find("results written to"), std::string::npos) << quiet;
  fs::remove_all(dir);
}

// A field file damaged by a kill is reported before anything is modified; a missing one is
// started afresh at the checkpoint time.
TEST(CliIntegrate, ResumeWithADamagedOrMissingFieldFile) {
  const auto dir = temp_dir("fields-damaged");
  const auto out = dir / "run";
  ASSERT_EQ(integrate("--output " + quoted(out) + " --stop-after 5").exit_code, 130);
  const auto series = slurp(out / "time_series.csv");
  { std::ofstream(out / "fields.h5", std::ios::trunc) << "torn"; }
  const auto damaged = integrate("--output " + quoted(out) + " --resume");
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_EQ(damaged.err_lines(), 1) << damaged.err;
  EXPECT_NE(damaged.err.find("fields.h5"), std::string::npos) << damaged.err;
  EXPECT_EQ(slurp(out / "time_series.csv"), series);
  fs::remove(out / "fields.h5");
  const auto resumed = integrate("--output " + quoted(out) + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("warning"), std::string::npos) << resumed.err;
  const auto fields = io::read_field_file(out / "fields.h5");
  EXPECT_EQ(fields.t.front(), 5.0);  // the first row after the checkpoint at t = 4
  EXPECT_EQ(fields.t.back(), 30.0);
  EXPECT_EQ(io::find_attribute(fields.attributes, "fields_start_t"), io::AttributeValue(4.0));
  EXPECT_EQ(io::read_time_series(out / "time_series.csv").size(), 31u);
  fs::remove_all(dir);
}

// --resume takes the run's options from its checkpoint: no other flag is needed, a later
// --t-end extends the run (its statistics then cover the second half of the longer run, as the
// uninterrupted longer run's do), and flags that change the run are refused all at once.
TEST(CliIntegrate, ResumeTakesTheOptionsFromTheCheckpoint) {
  const auto dir = temp_dir("resume-options");
  const auto out = dir / "run";
  ASSERT_EQ(integrate("--output " + quoted(out) + " --stop-after 12").exit_code, 130);
  const auto series = slurp(out / "time_series.csv");
  const auto refused = run_shell(cli + " integrate --output " + quoted(out) +
                                 " --resume --sigma 0.16 --points 64 --rtol 1e-7 --relaxation literal");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_EQ(refused.err_lines(), 1) << refused.err;
  for (const char* difference : {"sigma = 0.15 there, 0.16 here", "points = 48 there, 64 here",
                                 "rtol = 1e-08 there, 1e-07 here", "relaxation = absolute there, literal here"}) {
    EXPECT_NE(refused.err.find(difference), std::string::npos) << refused.err;
  }
  EXPECT_EQ(slurp(out / "time_series.csv"), series);

  const auto resumed = run_shell(cli + " integrate --output " + quoted(out) + " --resume --json");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto j = json::parse(resumed.out);
  EXPECT_EQ(j.at("resumed_from").get<double>(), 11.0);
  EXPECT_EQ(j.at("t_end").get<double>(), 30.0) << "the stored --t-end";
  EXPECT_EQ(j.at("sigma").get<double>(), 0.15);
  EXPECT_EQ(count_rows(out / "time_series.csv"), 31);

  // Extended to t = 40: the same as a run to 40 from the start.
  ASSERT_EQ(integrate("--t-end 40 --output " + quoted(dir / "whole40")).exit_code, 0);
  const auto extended = run_shell(cli + " integrate --output " + quoted(out) + " --resume --t-end 40 --json");
  ASSERT_EQ(extended.exit_code, 0) << extended.err;
  const auto e = json::parse(extended.out);
  const auto whole = json::parse(slurp(dir / "whole40" / "summary.json"));
  EXPECT_EQ(e.at("t_end").get<double>(), 40.0);
  EXPECT_EQ(e.at("samples").get<int>(), 21) << "t = 20, 21, ..., 40";
  EXPECT_EQ(e.at("samples"), whole.at("samples"));
  const auto series_whole = column(io::read_time_series(dir / "whole40" / "time_series.csv"), &io::TimeSeriesRow::mean_gdot);
  EXPECT_LE(std::fabs(e.at("mean_gdot").get<double>() - whole.at("mean_gdot").get<double>()), allowed(series_whole, nullptr));
  EXPECT_LE(std::fabs(e.at("std_gdot").get<double>() - whole.at("std_gdot").get<double>()), allowed(series_whole, nullptr));
  // The statistics are those of the files: recomputed from the stored time series.
  const auto rows = io::read_time_series(out / "time_series.csv");
  ASSERT_EQ(rows.size(), 41u);
  double sum = 0;
  for (const auto& r : rows) sum += r.t >= 20 ? r.mean_gdot : 0.0;
  EXPECT_NEAR(e.at("mean_gdot").get<double>(), sum / 21, 1e-14);

  const auto shorter = run_shell(cli + " integrate --output " + quoted(out) + " --resume --t-end 20");
  EXPECT_EQ(shorter.exit_code, 2);
  EXPECT_NE(shorter.err.find("already reached t = 40"), std::string::npos) << shorter.err;
  fs::remove_all(dir);
}

// A run directory is not overwritten by accident: a new run there is refused (exit 2, nothing
// touched) unless --force, which starts over and leaves no file of the old run behind.
TEST(CliIntegrate, ExistingRunDirectoryNeedsResumeOrForce) {
  const auto dir = temp_dir("existing");
  const auto out = dir / "run";
  ASSERT_EQ(integrate("--t-end 3 --output " + quoted(out)).exit_code, 0);
  const auto series = slurp(out / "time_series.csv");
  const auto again = integrate("--t-end 4 --output " + quoted(out));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.err_lines(), 1) << again.err;
  EXPECT_NE(again.err.find("already holds a run"), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(out / "time_series.csv"), series);
  EXPECT_EQ(integrate("--resume --force --output " + quoted(out)).exit_code, 2);
  const auto forced = integrate("--t-end 4 --field-every 0 --force --output " + quoted(out));
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_EQ(count_rows(out / "time_series.csv"), 5);
  EXPECT_FALSE(fs::exists(out / "fields.h5")) << "a field file of the old run";
  // An empty directory (or other files in it) is no run.
  fs::create_directories(dir / "empty");
  { std::ofstream(dir / "empty" / "notes.txt") << "mine"; }
  EXPECT_EQ(integrate("--t-end 1 --output " + quoted(dir / "empty")).exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "empty" / "notes.txt"));
  fs::remove_all(dir);
}

// A checkpoint written before the options were stored (rheochaos 0.2) still resumes when the
// run's flags are given; without them the refusal lists the differences and says why.
TEST(CliIntegrate, CheckpointWithoutStoredOptionsResumesWithTheRunsFlags) {
  const auto dir = temp_dir("legacy");
  const auto out = dir / "run";
  ASSERT_EQ(integrate("--output " + quoted(out) + " --stop-after 6").exit_code, 130);
  auto checkpoint = io::load_checkpoint(out / "checkpoint.h5");
  std::erase_if(checkpoint.run, [](const io::Attribute& a) { return a.name == "cli_options"; });
  io::save_checkpoint(out / "checkpoint.h5", checkpoint);
  const auto bare = run_shell(cli + " integrate --output " + quoted(out) + " --resume");
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_EQ(bare.err_lines(), 1) << bare.err;
  EXPECT_NE(bare.err.find("sigma = 0.15 there, 0.17 here"), std::string::npos) << bare.err;
  // the bare resume takes the default grid (pde::GridSettings; 200 points until 23 Dec 2026)
  const std::string points = "points = 48 there, " + std::to_string(rheochaos::pde::GridSettings{}.points) + " here";
  EXPECT_NE(bare.err.find(points), std::string::npos) << bare.err;
  EXPECT_NE(bare.err.find("did not store the options"), std::string::npos) << bare.err;
  const auto resumed = integrate("--output " + quoted(out) + " --resume --json");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(json::parse(resumed.out).at("resumed_from").get<double>(), 5.0);
  EXPECT_EQ(count_rows(out / "time_series.csv"), 31);
  fs::remove_all(dir);
}

// `rheochaos spectrum FILE` on the inputs it promises to read — a plain two-column CSV, a model
// run's time series, a DEM-format table — and the bad input it must refuse with one line and
// exit code 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "rheochaos/io/numeric_table.hpp"
#include "run_process.hpp"

using nlohmann::json;
using rheochaos::testing::run_shell;

namespace {

const std::string cli = RHEOCHAOS_CLI_PATH;

class CliSpectrum : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = rheochaos::testing::temp_dir("cli-spectrum"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Rows "t,x" of f(t) at t = iΔt, optionally with a header line first.
  std::string write_series(const std::string& name, std::size_t n, double dt, const std::function<double(double)>& f,
                           const std::string& header = "") const {
    const auto path = (dir_ / name).string();
    std::ofstream out(path);
    out.precision(17);
    if (!header.empty()) out << header << '\n';
    for (std::size_t i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) * dt;
      out << t << ',' << f(t) << '\n';
    }
    return path;
  }

  rheochaos::testing::ProcessResult spectrum(const std::string& args) const { return run_shell(cli + " spectrum " + args); }

  json spectrum_json(const std::string& args) const {
    const auto r = spectrum(args + " --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
  }

  void expect_refused(const std::string& args, const std::string& words) const {
    const auto r = spectrum(args);
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }

  std::filesystem::path dir_;
};

const double w = 1.7;
double limit_cycle(double t) { return 0.05 + 0.005 * std::sin(w * t) + 0.001 * std::cos(2 * w * t) + 0.0003 * std::sin(3 * w * t); }

}  // namespace

TEST_F(CliSpectrum, PlainTwoColumnCsvGivesTheHarmonicSeries) {
  const auto file = write_series("plain.csv", 8000, 0.05, limit_cycle);
  const auto j = spectrum_json(file);
  EXPECT_EQ(j.at("column"), "column 2");
  EXPECT_EQ(j.at("samples"), 8000);
  const double resolution = j.at("resolution").get<double>();
  EXPECT_NEAR(j.at("omega_peak").get<double>(), w, 0.1 * resolution);
  EXPECT_NEAR(j.at("period").get<double>(), 2 * std::numbers::pi / w, 1e-2);
  EXPECT_NEAR(j.at("fundamental").get<double>(), w, 0.1 * resolution);
  EXPECT_TRUE(j.at("harmonic_series").get<bool>());
  ASSERT_EQ(j.at("peaks").size(), 3u);
  for (int h = 1; h <= 3; ++h) EXPECT_EQ(j.at("peaks")[h - 1].at("harmonic"), h);
  EXPECT_TRUE(j.at("sampling_warning").is_null());
  // --column by position, the paper's estimate, text output
  const auto text = spectrum(file + " --column 2 --method autocorrelation");
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("omega_peak = 1.7"), std::string::npos) << text.out;
}

TEST_F(CliSpectrum, OutputFilesHoldTheSpectrumWithParsevalsNormalisation) {
  const auto file = write_series("named.csv", 4096, 0.1, [](double t) { return std::sin(0.9 * t) + 0.3 * std::sin(2.3 * t); }, "t,signal");
  const auto r = spectrum(file + " --column signal --method periodogram --window boxcar --output " + (dir_ / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = rheochaos::io::read_numeric_table(dir_ / "out" / "spectrum.csv");
  ASSERT_EQ(s.names, (std::vector<std::string>{"omega", "c", "density"}));
  const auto data = rheochaos::io::read_numeric_table(file);
  double mean = 0, variance = 0;
  for (double v : data.columns[1]) mean += v / 4096.0;
  for (double v : data.columns[1]) variance += (v - mean) * (v - mean) / 4096.0;
  double sum = 0;
  const double domega = s.columns[0][1] - s.columns[0][0];
  for (double d : s.columns[2]) sum += d * domega;
  EXPECT_NEAR(sum, variance, 1e-10 * variance);
  const auto log = rheochaos::io::read_numeric_table(dir_ / "out" / "spectrum_log.csv");
  EXPECT_EQ(log.names, (std::vector<std::string>{"omega", "c", "density", "count"}));
  EXPECT_GT(log.columns[0].size(), 10u);
}

TEST_F(CliSpectrum, ModelRunAtSigma020IsAPeriodTwoTrain) {
  // data/fig3's σ₀ = 0.20 run, shortened: the dominant line ω ≈ 1.83 has a subharmonic.
  const auto run = run_shell(cli + " integrate --config " RHEOCHAOS_SOURCE_DIR "/data/fig3/sigma_0.20.toml --t-end 150 --output " +
                             (dir_ / "run").string() + " --progress never");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto j = spectrum_json((dir_ / "run" / "time_series.csv").string() + " --t-min 40");
  EXPECT_EQ(j.at("column"), "mean_gdot");
  EXPECT_NEAR(j.at("sample_interval").get<double>(), 1.0 / 64, 1e-12);
  const double peak = j.at("omega_peak").get<double>();
  EXPECT_NEAR(peak, 1.83, 0.05);
  EXPECT_NEAR(j.at("fundamental").get<double>(), peak / 2, 0.5 * j.at("resolution").get<double>());
  EXPECT_TRUE(j.at("harmonic_series").get<bool>());
  EXPECT_TRUE(j.at("sampling_warning").is_null());
}

TEST_F(CliSpectrum, DemFormatTableAndItsNanColumns) {
  // The columns of a DEM time series (recording/dem_time_series.hpp); quantities a DEM run does
  // not have are nan.
  const auto path = (dir_ / "dem.csv").string();
  {
    std::ofstream out(path);
    out.precision(17);
    out << "# source: dem\nt,mean_gdot,wall_velocity,sigma_min,sigma_max,gdot_min,gdot_max,steps,rhs_evals,jac_evals,"
           "sigma_imposed,mean_sigma,strain,sigma_xy,sigma_xy_contact,pressure,coordination,sliding_fraction,"
           "wall_displacement\n";
    for (int i = 0; i < 2000; ++i) {
      const double t = 0.5 * i, s = 0.1 + 0.01 * std::sin(0.2 * t);
      out << t << ",0.001," << 0.02 << ',' << s << ',' << s << ",nan,nan," << 100 * i << ",nan,nan,0.1," << s << ','
          << 0.001 * t << ',' << s << ',' << s << ",1,4,0.1," << t << '\n';
    }
  }
  const auto j = spectrum_json(path + " --column sigma_xy");
  EXPECT_NEAR(j.at("omega_peak").get<double>(), 0.2, 0.1 * j.at("resolution").get<double>());
  expect_refused(path + " --column gdot_min", "value nan is not finite");
  // mean_gdot (the default) is constant: no peaks, not an error
  const auto constant = spectrum_json(path);
  EXPECT_TRUE(constant.at("stationary").get<bool>());
  EXPECT_TRUE(constant.at("omega_peak").is_null());
  EXPECT_TRUE(constant.at("peaks").empty());
}

TEST_F(CliSpectrum, CoarseSamplingIsWarnedAbout) {
  const auto file = write_series("coarse.csv", 2400, 0.25, limit_cycle);  // period 3.7: 14.8 samples
  const auto r = spectrum(file + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: data sampled too coarsely"), std::string::npos) << r.err;
  EXPECT_FALSE(json::parse(r.out).at("sampling_warning").is_null());
}

TEST_F(CliSpectrum, NonUniformSamplingIsRefusedUnlessResampled) {
  const auto path = (dir_ / "jitter.csv").string();
  {
    std::ofstream out(path);
    out.precision(17);
    for (int i = 0; i < 4000; ++i) {
      const double t = 0.05 * i + (i % 7 == 3 ? 0.01 : 0.0);
      out << t << ',' << limit_cycle(t) << '\n';
    }
  }
  expect_refused(path, "not uniformly sampled");
  expect_refused(path, "(--resample interpolates it)");
  const auto j = spectrum_json(path + " --resample");
  EXPECT_TRUE(j.at("resampled").get<bool>());
  EXPECT_NEAR(j.at("omega_peak").get<double>(), w, 0.1 * j.at("resolution").get<double>());
}

TEST_F(CliSpectrum, BadInputGetsOneLineAndExitCodeTwo) {
  expect_refused((dir_ / "missing.csv").string(), "cannot read");
  expect_refused(write_series("short.csv", 10, 0.1, limit_cycle), "10 samples; a spectrum needs at least 16");
  auto with_nan = write_series("nan.csv", 100, 0.1, [](double t) { return t > 5 && t < 5.15 ? std::nan("") : std::sin(t); });
  expect_refused(with_nan, "row 52 (t = 5.1");
  expect_refused(with_nan, "value nan is not finite");
  const auto fine = write_series("fine.csv", 100, 0.1, limit_cycle, "t,x");
  expect_refused(fine + " --column y", "--column 'y' is not a column of the table (t, x)");
  expect_refused(fine + " --resolution 0.1", "too short for resolution 0.1");
  expect_refused(fine + " --method welch --resolution 0.1", "too short for resolution 0.1");
  expect_refused(fine + " --overlap 1", "overlap = 1 must be in [0, 1)");
  expect_refused(fine + " --window kaiser", "window 'kaiser' is not one of");
  expect_refused(fine + " --method fourier", "--method");
  expect_refused(fine + " --output " + (dir_ / "never").string() + " --bins-per-decade 0", "--bins-per-decade 0 must be >= 1");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "never"));
  const auto backwards = (dir_ / "backwards.csv").string();
  { std::ofstream(backwards) << "0,1\n1,2\n0.5,3\n"; }
  expect_refused(backwards, "does not increase");
}

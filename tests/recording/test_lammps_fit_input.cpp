// LAMMPS logs as fit inputs (recording/lammps_fit_input.hpp, fit_files.hpp), on logs of real lmp
// runs of the decks `dem export-lammps` writes (tests/data/lammps, make_logs.sh): the same
// numbers as the thermo reader's own summary and time_series.csv (`dem lammps-thermo`), the
// logs of one packing assembled into one flow curve, and the wrong kind of log refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "rheochaos/recording/dem_files.hpp"
#include "rheochaos/recording/fit_files.hpp"
#include "run_process.hpp"

using namespace rheochaos;

namespace {

const std::filesystem::path logs = std::filesystem::path(RHEOCHAOS_SOURCE_DIR) / "tests" / "data" / "lammps";
const std::vector<std::string> rates{"0.002", "0.005", "0.01", "0.02", "0.05"};

std::filesystem::path rate_log(const std::string& rate) { return logs / ("rate_" + rate + ".log"); }

// The message of the std::invalid_argument that f throws ("" if none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// A copy of a log with `from` replaced by `to` in every line (e.g. a column renamed).
std::filesystem::path edited(const std::filesystem::path& dir, const std::filesystem::path& log, const std::string& from,
                             const std::string& to, std::size_t max_lines = 100000) {
  std::ifstream in(log);
  const auto out_path = dir / ("edited_" + log.filename().string());
  std::ofstream out(out_path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line) && n < max_lines; ++n) {
    for (auto at = line.find(from); !from.empty() && at != std::string::npos; at = line.find(from, at + to.size())) {
      line.replace(at, from.size(), to);
    }
    out << line << '\n';
  }
  return out_path;
}

}  // namespace

TEST(LammpsFitInput, LogsAreRecognisedByTheirBannerAndCarryTheirPhi) {
  EXPECT_TRUE(recording::is_lammps_log(rate_log("0.01")));
  EXPECT_TRUE(recording::is_lammps_log(logs / "stress_step.log"));
  EXPECT_FALSE(recording::is_lammps_log(logs / "make_logs.sh"));
  EXPECT_FALSE(recording::is_lammps_log(logs / "missing.log"));
  EXPECT_TRUE(recording::reads_as_lammps(logs / "make_logs.sh", recording::DataFormat::lammps));
  EXPECT_FALSE(recording::reads_as_lammps(rate_log("0.01"), recording::DataFormat::csv));
  EXPECT_EQ(recording::lammps_log_phi(rate_log("0.01")), 0.78);
  EXPECT_EQ(recording::lammps_log_phi(logs / "stress_step.log"), 0.8);
  EXPECT_TRUE(std::isnan(recording::lammps_log_phi(logs / "make_logs.sh")));
  EXPECT_EQ(recording::parse_data_format("lammps"), recording::DataFormat::lammps);
  EXPECT_NE(refusal([] { (void)recording::parse_data_format("hdf5"); }).find("--format 'hdf5'"), std::string::npos);
}

TEST(LammpsFitInput, ARateControlledLogIsOnePointOfTheThermoReadersNumbers) {
  for (const auto& rate : rates) {
    const auto point = recording::read_lammps_flow_point(rate_log(rate), {0.3, 10});
    const auto summary = recording::thermo_summary(recording::read_lammps_log(rate_log(rate)), 0.3, 10);
    const auto field = [&](const std::string& name) {
      for (const auto& [key, value] : summary.fields) {
        if (key == name) return std::get<double>(value);
      }
      ADD_FAILURE() << name;
      return 0.0;
    };
    EXPECT_NEAR(point.rate, std::stod(rate), 1e-15) << rate;
    EXPECT_EQ(point.sigma_xy.mean, field("sigma_xy")) << rate;
    EXPECT_EQ(point.sigma_xy.error, field("sigma_err")) << rate;
    EXPECT_GT(point.sigma_xy.mean, 0.0);
    EXPECT_EQ(point.phi, 0.78);
  }
}

TEST(LammpsFitInput, TheLogsOfOnePackingFormOneFlowCurveNextToCsvFiles) {
  const auto dir = rheochaos::testing::temp_dir("lammps-fit-input");
  {
    std::ofstream(dir / "curve.csv") << "# phi: 0.8\nsigma,gdot\n0.01,0.001\n0.02,0.004\n0.03,0.01\n0.05,0.03\n";
  }
  std::vector<recording::FlowCurveInput> inputs;
  recording::FlowCurveReading how;
  inputs.push_back(recording::read_flow_curve_input(rate_log("0.002"), how));
  inputs.push_back(recording::read_flow_curve_input(dir / "curve.csv", how));
  for (std::size_t k = 1; k < rates.size(); ++k) inputs.push_back(recording::read_flow_curve_input(rate_log(rates[k]), how));
  EXPECT_TRUE(inputs.front().lammps_point);
  EXPECT_FALSE(inputs[1].lammps_point);
  auto sets = recording::assemble_flow_curves(inputs);
  ASSERT_EQ(sets.size(), 2u);  // the logs' set first (its first log came first), then the CSV's
  EXPECT_EQ(sets[0].phi, 0.78);
  EXPECT_EQ(sets[0].size(), 5u);
  EXPECT_EQ(sets[0].gdot_err, std::vector<double>(5, 0.0));  // imposed rates, as the DEM's rate scans
  EXPECT_EQ(sets[0].sigma_err.size(), 5u);
  EXPECT_NE(sets[0].source.find("rate_0.05.log"), std::string::npos);
  EXPECT_EQ(sets[1].phi, 0.8);
  EXPECT_EQ(sets[1].size(), 4u);
  // φ given per file: the two fast logs another packing, a set of their own
  inputs.clear();
  for (std::size_t k = 0; k < rates.size(); ++k) {
    how.phi = k < 3 ? 0.78 : 0.79;
    inputs.push_back(recording::read_flow_curve_input(rate_log(rates[k]), how));
  }
  sets = recording::assemble_flow_curves(inputs);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].size(), 3u);
  EXPECT_EQ(sets[1].size(), 2u);
  EXPECT_EQ(sets[1].phi, 0.79);
  // a log without its banner is read as one when told so
  {
    const auto bare = edited(dir, rate_log("0.01"), "LAMMPS (", "lmp (");
    EXPECT_FALSE(recording::is_lammps_log(bare));
    recording::FlowCurveReading told;
    told.format = recording::DataFormat::lammps;
    const auto point = recording::read_flow_curve_input(bare, told);
    EXPECT_TRUE(point.lammps_point);
    EXPECT_EQ(point.data.sigma, recording::read_flow_curve_input(rate_log("0.01"), {}).data.sigma);
  }
  // too few rows for the blocks: a NaN error, dropped like the DEM's on request
  how = {};
  how.lammps.transient = 1.9;  // 2 rows left for 10 blocks
  EXPECT_NE(refusal([&] { (void)recording::read_flow_curve_input(rate_log("0.01"), how); }).find("rate_0.01.log, point 1: sigma error = nan"),
            std::string::npos);
  how.drop_unestimated = true;
  const auto dropped = recording::read_flow_curve_input(rate_log("0.01"), how);
  EXPECT_EQ(dropped.dropped, 1u);
  EXPECT_EQ(dropped.data.size(), 0u);
  std::filesystem::remove_all(dir);
}

TEST(LammpsFitInput, AStressControlledLogIsTheTimeSeriesTheThermoReaderWrites) {
  const auto dir = rheochaos::testing::temp_dir("lammps-fit-series");
  const auto log = logs / "stress_step.log";
  recording::write_thermo_files(dir, recording::read_lammps_log(log), {});
  const auto from_log = recording::read_step_response(log, 50.0);
  const auto from_csv = recording::read_step_response(dir / "time_series.csv", 50.0);
  ASSERT_EQ(from_log.t.size(), 100u);
  EXPECT_EQ(from_log.t, from_csv.t);
  EXPECT_EQ(from_log.gdot, from_csv.gdot);
  EXPECT_TRUE(from_log.gdot_err.empty());
  EXPECT_EQ(from_log.t.front(), 1.0);  // timed from the step
  const auto series_log = recording::read_rate_series(log, 50.0);
  const auto series_csv = recording::read_rate_series(dir / "time_series.csv", 50.0);
  EXPECT_EQ(series_log.t, series_csv.t);
  EXPECT_EQ(series_log.gdot, series_csv.gdot);
  EXPECT_EQ(series_log.t.front(), 51.0);
  // the deck's step (dem export-lammps --sigma 0.01 --sigma-final 0.02 --t-change 50), as LAMMPS ran it
  for (const auto& sample : dem::thermo_samples(recording::read_lammps_log(log))) {
    EXPECT_EQ(sample.sigma_imposed, sample.time < 50.0 ? 0.01 : 0.02) << sample.time;
  }
  std::filesystem::remove_all(dir);
}

TEST(LammpsFitInput, TheWrongLogIsRefusedByName) {
  const auto dir = rheochaos::testing::temp_dir("lammps-fit-bad");
  const auto step = logs / "stress_step.log";
  const recording::FlowCurveReading how;
  const std::vector<std::pair<std::string, std::string>> cases{
      {refusal([&] { (void)recording::read_flow_curve_input(step, how); }), "stress_step.log: a stress-controlled LAMMPS run"},
      {refusal([&] { (void)recording::read_step_response(rate_log("0.01"), 0.0); }), "rate_0.01.log: a rate-controlled LAMMPS run"},
      {refusal([&] { (void)recording::read_rate_series(rate_log("0.01"), 0.0); }), "rate-controlled"},
      {refusal([&] { (void)recording::read_flow_curve_input(edited(dir, rate_log("0.01"), "", "", 40), how); }),
       "no LAMMPS thermo table"},
      {refusal([&] { (void)recording::read_flow_curve_input(edited(dir, rate_log("0.01"), "v_sigma_xy", "v_sxy"), how); }),
       "has no column 'v_sigma_xy'"},
      {refusal([&] { (void)recording::read_flow_curve_input(edited(dir, rate_log("0.005"), "   10         0.05 ", "   10         0.06 "), how); }),
       "edited_rate_0.005.log: LAMMPS thermo output: v_strain is not linear in Time (off by 0.0099"},
      {refusal([&] { (void)recording::read_rate_series(edited(dir, step, "v_gdot", "v_rate"), 0.0); }),
       "has no column 'v_gdot'"},
      {refusal([&] {
         std::vector<recording::FlowCurveInput> one;
         one.push_back(recording::read_flow_curve_input(edited(dir, rate_log("0.01"), "phi=", "packing="), how));
         (void)recording::assemble_flow_curves(one);
       }),
       "phi is not known"},
      {refusal([&] {
         recording::FlowCurveReading late;
         late.lammps.transient = 5.0;
         (void)recording::read_flow_curve_input(rate_log("0.01"), late);
       }),
       "no thermo row after the transient strain 5 (the run reached strain 2)"},
  };
  for (const auto& [message, mention] : cases) EXPECT_NE(message.find(mention), std::string::npos) << message;
  std::filesystem::remove_all(dir);
}

// The files of DEM runs (recording/): the DEM time series resumes at a time (torn last line
// dropped, rows after it dropped, rows before it unchanged), a checkpoint file round-trips a
// RunState and refuses another run naming the parameter, flowcurve.csv has its one layout.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/recording/dem_checkpoint_file.hpp"
#include "rheochaos/recording/dem_recorded_run.hpp"
#include "rheochaos/recording/dem_time_series.hpp"
#include "rheochaos/recording/flow_curve_file.hpp"
#include "run_process.hpp"

namespace rheochaos::recording {
namespace {

dem::Sample sample(std::uint64_t step) {
  dem::Sample s;
  s.step = step;
  s.time = 0.05 * static_cast<double>(step);
  s.gamma_dot = 0.01;
  s.sigma_xy = 0.001 * static_cast<double>(step) + 1.0 / 3.0;
  return s;
}

}  // namespace

TEST(DemTimeSeries, ResumeKeepsRowsUpToTheTimeAndDropsATornLine) {
  const auto dir = testing::temp_dir("dem-series");
  const auto path = dir / "time_series.csv";
  {
    DemTimeSeriesWriter w(path, {{"command", "dem shear"}});
    for (std::uint64_t k = 0; k <= 100; k += 20) w.write(sample(k));
  }
  const auto before = testing::slurp(path);
  {
    std::ofstream torn(path, std::ios::app);
    torn << "6,0.01,0.0";  // a run killed mid-row
  }
  {
    auto w = DemTimeSeriesWriter::resume(path, 3.0);  // keeps t = 0, 1, 2, 3
    EXPECT_EQ(w.rows(), 4u);
    for (std::uint64_t k = 80; k <= 100; k += 20) w.write(sample(k));
  }
  const auto after = testing::slurp(path);
  // the same rows as the uninterrupted file, plus the resume note
  EXPECT_EQ(after.substr(after.find("t,mean_gdot")), before.substr(before.find("t,mean_gdot")));
  EXPECT_NE(after.find("# resumed_at_t: 3\n"), std::string::npos);
  {
    std::ofstream other(dir / "other.csv");
    other << "t,mean_gdot\n0,1\n";
  }
  EXPECT_THROW((void)DemTimeSeriesWriter::resume(dir / "other.csv", 1.0), std::runtime_error);
  EXPECT_THROW((void)DemTimeSeriesWriter::resume(dir / "missing.csv", 1.0), std::runtime_error);
  std::filesystem::remove_all(dir);
}

TEST(DemCheckpointFile, RoundTripAndRefusalNamingTheParameter) {
  const auto dir = testing::temp_dir("dem-checkpoint");
  dem::RunState state;
  state.protocol = dem::Protocol::walls;
  state.simulation.particles.add(1.0, 2.0, 0.5);
  state.simulation.pairs.offsets = {0, 0};
  state.simulation.disp_x = state.simulation.disp_y = {0.0};
  state.simulation.time = 12.5;
  state.step = 250;
  state.clock = 12.5;
  state.samples = {sample(0), sample(20)};
  const io::Metadata parameters{{"protocol", "walls"}, {"sigma", "0.02"}, {"particles", "1"}};
  save_dem_checkpoint(dir / "checkpoint.h5", state, parameters);
  const auto back = load_dem_checkpoint(dir / "checkpoint.h5", parameters);
  EXPECT_EQ(back.protocol, dem::Protocol::walls);
  EXPECT_EQ(back.step, 250u);
  EXPECT_EQ(back.clock, 12.5);
  EXPECT_EQ(back.simulation.particles.y, state.simulation.particles.y);
  ASSERT_EQ(back.samples.size(), 2u);
  EXPECT_EQ(back.samples[1].sigma_xy, state.samples[1].sigma_xy);
  try {
    (void)load_dem_checkpoint(dir / "checkpoint.h5", {{"protocol", "walls"}, {"sigma", "0.03"}, {"particles", "1"}});
    ADD_FAILURE() << "another run accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("sigma = 0.02 there, 0.03 here"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)load_dem_checkpoint(dir / "missing.h5", parameters), std::invalid_argument);
  // the layout version is a number in the file; checkpoints that stored it as text still load
  auto raw = io::load_checkpoint(dir / "checkpoint.h5");
  EXPECT_EQ(io::find_attribute(raw.run, "layout_version"), io::AttributeValue(std::int64_t{2}));
  for (auto& attribute : raw.run) {
    if (attribute.name == "layout_version") attribute.value = std::string("2");
  }
  io::save_checkpoint(dir / "checkpoint.h5", raw);
  EXPECT_EQ(load_dem_checkpoint(dir / "checkpoint.h5", parameters).step, 250u);
  std::filesystem::remove_all(dir);
}

TEST(DemFlowCurveFile, OneLayoutWithControlAndPhi) {
  const auto dir = testing::temp_dir("dem-flowcurve-file");
  dem::SteadyState p;
  p.gamma_dot = base::block_average(std::vector<double>(20, 0.01), 4);
  p.sigma_xy = base::block_average(std::vector<double>{1, 2}, 4);  // too few: nan with a reason
  write_flow_curve(dir / "flowcurve.csv", {p}, dem::Protocol::rate_scan, {{"phi", "0.8"}});
  const auto text = testing::slurp(dir / "flowcurve.csv");
  EXPECT_NE(text.find("# phi: 0.8\n# control: rate\n"), std::string::npos) << text;
  EXPECT_NE(text.find("rate,rate_err,sigma_xy,sigma_err,pressure,pressure_err,sigma_xy_contact,coordination,"
                      "sliding_fraction,sigma_imposed,std_gdot,samples,steps\n0.01,0,1.5,nan,"),
            std::string::npos)
      << text;
  EXPECT_THROW(write_flow_curve(dir / "x.csv", {p}, dem::Protocol::shear, {}), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace rheochaos::recording

namespace rheochaos::recording {
namespace {

// Stops the run once a sample at or after `step` has been taken.
struct StopAt final : dem::Observer {
  explicit StopAt(std::uint64_t s) : step(s) {}
  void on_sample(const dem::Simulation&, const dem::Sample& sample) override {
    if (sample.step >= step) flag.store(true);
  }
  std::uint64_t step;
  std::atomic<bool> flag{false};
};

}  // namespace

// run_recorded as a library user calls it: stopped, the state is in DIR/checkpoint.h5 and the
// summary says where it stopped; resumed from the directory, the run ends in the state of the
// uninterrupted one, with the same time series.
TEST(DemRecordedRun, StopWritesTheCheckpointAndResumeFromTheDirectoryContinuesBitForBit) {
  const auto dir = testing::temp_dir("dem-recorded");
  dem::PackingSettings packing;
  packing.particles = 120;
  dem::Run<dem::ShearProtocol> run;
  run.system.packing = packing;
  run.numerics.threads = 1;
  run.output.sample_every = 10;
  run.protocol.rate = 0.02;
  run.protocol.strain = 0.2;
  run.protocol.transient_strain = 0.05;
  run.protocol.blocks = 4;

  const auto in = [&](const char* name, bool resume) {
    DemOutputSettings out;
    out.directory = dir / name;
    out.resume = resume;
    return out;
  };
  StopAt stop(100);
  const auto stopped = run_recorded(run, in("a", false), {&stop}, &stop.flag);
  ASSERT_EQ(stopped.outcome.status, dem::RunStatus::stopped);
  ASSERT_TRUE(stopped.checkpoint.has_value());
  EXPECT_TRUE(std::filesystem::exists(*stopped.checkpoint));
  EXPECT_EQ(stopped.summary.stopped_at.rfind("at strain ", 0), 0u) << stopped.summary.stopped_at;
  const auto resumed = run_recorded(run, in("a", true));
  ASSERT_EQ(resumed.outcome.status, dem::RunStatus::completed);
  const auto whole = run_recorded(run, in("b", false));
  EXPECT_EQ(dem::state_hash(resumed.outcome.state.simulation.particles),
            dem::state_hash(whole.outcome.state.simulation.particles));
  EXPECT_EQ(resumed.outcome.result.sigma_xy.mean, whole.outcome.result.sigma_xy.mean);
  const auto rows = [](const std::filesystem::path& p) {
    const auto text = testing::slurp(p);
    return text.substr(text.find("\nt,mean_gdot"));
  };
  EXPECT_EQ(rows(dir / "a" / "time_series.csv"), rows(dir / "b" / "time_series.csv"));
  EXPECT_THROW((void)run_recorded(run, in("missing", true)), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace rheochaos::recording

// Integration tests of 'rheochaos dem ...': JSON summaries, bit-for-bit resume, bad input
// (exit 2, nothing written), and the LAMMPS bridge against Debian's lmp on the same packing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/hdf5_field_writer.hpp"
#include "rheochaos/io/hdf5_map_writer.hpp"
#include "rheochaos/io/numeric_table.hpp"
#include "rheochaos/io/time_series_writer.hpp"
#include "run_process.hpp"

namespace {

using rheochaos::testing::run_shell;
using rheochaos::testing::temp_dir;
const std::string cli = RHEOCHAOS_CLI_PATH;

nlohmann::json run_json(const std::string& args, int expected_exit = 0) {
  const auto r = run_shell(cli + " " + args + " --json");
  EXPECT_EQ(r.exit_code, expected_exit) << args << "\n" << r.err;
  if (r.exit_code != expected_exit) return {};
  return nlohmann::json::parse(r.out);
}

// The data lines (no '#' metadata) of a CSV file.
std::string data_rows(const std::filesystem::path& p) {
  std::string out, line;
  std::istringstream in(rheochaos::testing::slurp(p));
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] != '#') out += line + "\n";
  }
  return out;
}

// A column of a CSV file with '#' metadata and a header row.
std::vector<double> csv_column(const std::filesystem::path& p, const std::string& name) {
  const auto table = rheochaos::io::read_numeric_table(p);
  for (std::size_t j = 0; j < table.names.size(); ++j) {
    if (table.names[j] == name) return table.columns[j];
  }
  ADD_FAILURE() << p << " has no column " << name;
  return {};
}

// Starts `args` (with --json, output to DIR/cli.out, DIR/cli.err) in the background, sends
// `signal` once `trigger` (a shell condition) holds — polled every 50 ms for at most 60 s —
// and returns the exit code of the run.
int interrupt(const std::string& args, const std::filesystem::path& dir, const std::string& trigger,
              const std::string& signal) {
  const std::string script = cli + " " + args + " --json >" + (dir / "cli.out").string() + " 2>" +
                             (dir / "cli.err").string() + " & pid=$!; n=0; while [ $n -lt 1200 ]; do if " + trigger +
                             "; then break; fi; sleep 0.05; n=$((n+1)); done; kill -" + signal +
                             " $pid; wait $pid; echo $?";
  const auto r = run_shell("sh -c '" + script + "'");
  return std::stoi(r.out);
}

// The condition "the run has installed its SIGINT handler (SigCgt in /proc), then `seconds` more
// have passed": a signal sent earlier would kill a loaded or sanitised process before it can
// checkpoint, which is not what these tests are about.
std::string handlers_installed_then(double seconds) {
  return "m=$(sed -n \"s/^SigCgt:[[:space:]]*//p\" /proc/$pid/status 2>/dev/null); [ $(( 0x${m:-0} & 2 )) -ne 0 ] && sleep " +
         std::to_string(seconds);
}

// The condition "DIR/time_series.csv has more than `rows` data rows".
std::string rows_written(const std::filesystem::path& file, int rows) {
  return "[ $(grep -vc \"^#\" " + file.string() + " 2>/dev/null || echo 0) -gt " + std::to_string(rows + 1) + " ]";
}

}  // namespace

TEST(DemCli, CollideReportsRestitutionAndContactTime) {
  const auto j = run_json("dem collide --k 1 --eta 1");
  ASSERT_TRUE(j.contains("restitution"));
  EXPECT_NEAR(j["restitution"].get<double>(), 0.305, 1e-3);
  EXPECT_NEAR(j["contact_time"].get<double>(), 2.375, 2e-3);
  const auto k10 = run_json("dem collide --k 10 --eta 1");
  EXPECT_NEAR(k10["restitution"].get<double>(), k10["restitution_closed_form"].get<double>(), 1e-3);
}

TEST(DemCli, ShearJsonHasTheSummaryFields) {
  const auto j = run_json("dem shear --particles 400 --phi 0.8 --rate 0.02 --strain 0.6 --transient 0.2 --seed 3 "
                          "--dt 0.05 --mu 2 --threads 1");
  for (const char* key : {"sigma_xy", "pressure", "sigma_err", "particle_steps_per_s", "coordination",
                          "sliding_fraction"}) {
    ASSERT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j["sigma_xy"].get<double>(), 0.0);
  EXPECT_GT(j["pressure"].get<double>(), 0.0);
  EXPECT_GT(j["sigma_err"].get<double>(), 0.0);
  EXPECT_GT(j["particle_steps_per_s"].get<double>(), 0.0);
}

TEST(DemCli, ResumedShearRunIsBitForBitTheUninterruptedOne) {
  const auto dir = temp_dir("dem-resume");
  const std::string common = "dem shear --particles 300 --phi 0.8 --rate 0.02 --strain 0.8 --transient 0.2 --seed 5 "
                             "--threads 1";
  const auto full = run_json(common);
  const auto out = (dir / "run").string();
  const auto stopped = run_json(common + " --output " + out + " --stop-after 0.4", 130);
  ASSERT_TRUE(stopped.value("stopped", false));
  ASSERT_TRUE(std::filesystem::exists(dir / "run" / "checkpoint.h5"));
  const auto resumed = run_json(common + " --output " + out + " --resume");
  ASSERT_FALSE(resumed["resumed_from"].is_null());
  EXPECT_EQ(full["state_hash"], resumed["state_hash"]);
  EXPECT_EQ(full["sigma_xy"].get<double>(), resumed["sigma_xy"].get<double>());
  EXPECT_EQ(full["sigma_err"].get<double>(), resumed["sigma_err"].get<double>());
  // a different run refuses the checkpoint
  const auto other = run_shell(cli + " dem shear --particles 300 --phi 0.8 --rate 0.03 --strain 0.8 --transient 0.2 "
                                     "--seed 5 --output " + out + " --resume");
  EXPECT_EQ(other.exit_code, 2) << other.err;
  std::filesystem::remove_all(dir);
}

TEST(DemCli, BadInputExitsTwoAndWritesNothing) {
  const auto dir = temp_dir("dem-bad");
  const std::vector<std::string> bad{
      "dem shear --particles 300 --phi 0.95",          // beyond close packing
      "dem shear --particles 300 --phi 0.88",          // beyond what the preparation reaches
      "dem shear --particles 300 --dt 0.6",            // dt too large for t_c = 2.37
      "dem shear --particles 300 --mu -0.5",           // negative friction
      "dem shear --particles 2 --phi 0.5",             // box smaller than the particles
      "dem stress --particles 300 --sigma 0.01 --t-end -1",
      "dem shear --input /nonexistent/config.txt",
  };
  int k = 0;
  for (const auto& args : bad) {
    const auto out = dir / ("out" + std::to_string(k++));
    const auto r = run_shell(cli + " " + args + " --output " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << args;
    EXPECT_EQ(r.err_lines(), 1) << args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
  // overlapping input configuration
  {
    std::ofstream cfg(dir / "overlap.txt");
    cfg << "10 10\n2 2 0.5\n2.3 2 0.5\n6 6 0.5\n";
  }
  const auto r = run_shell(cli + " dem shear --input " + (dir / "overlap.txt").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("overlap"), std::string::npos) << r.err;
  // unreadable / not a LAMMPS log
  {
    std::ofstream junk(dir / "junk.log");
    junk << "this is not a LAMMPS log\n";
  }
  for (const auto& path : {(dir / "junk.log").string(), (dir / "missing.log").string()}) {
    const auto t = run_shell(cli + " dem lammps-thermo " + path + " --output " + (dir / "thermo").string());
    EXPECT_EQ(t.exit_code, 2) << t.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "thermo"));
  }
  std::filesystem::remove_all(dir);
}

TEST(DemCli, StressControlWritesTheSharedTimeSeries) {
  const auto dir = temp_dir("dem-stress");
  const auto j = run_json("dem stress --particles 400 --phi 0.8 --sigma 0.02 --t-end 40 --seed 2 --threads 1 --output " +
                          (dir / "s").string());
  ASSERT_TRUE(j.contains("final_wall_velocity"));
  EXPECT_GT(j["wall_displacement"].get<double>(), 0.0);  // pushed along +x
  const auto text = rheochaos::testing::slurp(dir / "s" / "time_series.csv");
  EXPECT_NE(text.find("t,mean_gdot,wall_velocity"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(DemCli, ResumedStressRunIsBitForBitTheUninterruptedOne) {
  const auto dir = temp_dir("dem-stress-resume");
  const std::string common =
      "dem stress --particles 300 --sigma 0.02 --t-end 20 --seed 2 --threads 1 --fields-every 5 --map-cells 6";
  const auto full = run_json(common + " --output " + (dir / "a").string());
  const auto stopped = run_json(common + " --output " + (dir / "b").string() + " --stop-after 8", 130);
  ASSERT_TRUE(stopped.value("stopped", false));
  const auto resumed = run_json(common + " --output " + (dir / "b").string() + " --resume");
  EXPECT_EQ(full["state_hash"], resumed["state_hash"]);
  EXPECT_EQ(full["mean_gdot"].get<double>(), resumed["mean_gdot"].get<double>());
  EXPECT_EQ(full["samples"], resumed["samples"]);
  const auto rows = [](const std::filesystem::path& p) {
    std::string out, line;
    std::istringstream in(rheochaos::testing::slurp(p));
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] != '#') out += line + "\n";
    }
    return out;
  };
  EXPECT_EQ(rows(dir / "a" / "time_series.csv"), rows(dir / "b" / "time_series.csv"));
  // the stress maps were reopened at the checkpoint: same times and values as the uninterrupted run
  const auto maps_a = rheochaos::io::read_map_file(dir / "a" / "stress_maps.h5");
  const auto maps_b = rheochaos::io::read_map_file(dir / "b" / "stress_maps.h5");
  ASSERT_EQ(maps_a.t.size(), 5u);  // t = 0, 5, ..., 20 (up to the rounding of the accumulated time)
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(maps_a.t[k], 5.0 * static_cast<double>(k), 1e-9);
  EXPECT_EQ(maps_a.t, maps_b.t);
  ASSERT_EQ(maps_a.quantities.size(), maps_b.quantities.size());
  for (std::size_t q = 0; q < maps_a.quantities.size(); ++q) {
    EXPECT_EQ(maps_a.quantities[q], maps_b.quantities[q]) << maps_a.quantities[q].first;
  }
  std::filesystem::remove_all(dir);
}

TEST(DemCli, StressMapsGoToHdf5AtTheFieldTimes) {
  const auto dir = temp_dir("dem-maps");
  const auto out = dir / "m";
  run_json("dem shear --particles 300 --phi 0.8 --rate 0.02 --strain 0.4 --transient 0.1 --seed 3 --threads 1 "
           "--fields-every 0.1 --field-bins 8 --map-cells 7 --output " + out.string());
  ASSERT_TRUE(std::filesystem::exists(out / "stress_maps.h5"));
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    EXPECT_EQ(entry.path().extension() == ".csv" && entry.path().filename().string().rfind("stress_map_", 0) == 0,
              false) << entry.path();
  }
  const auto maps = rheochaos::io::read_map_file(out / "stress_maps.h5");
  const auto fields = rheochaos::io::read_field_file(out / "fields.h5");
  ASSERT_EQ(maps.nx(), 7u);
  ASSERT_EQ(maps.ny(), 7u);
  ASSERT_GE(maps.maps(), 4u);
  EXPECT_EQ(maps.t, fields.t);  // one map per profile row, at the same strains
  // the profiles under their own names, the parameters as numbers
  EXPECT_EQ(fields.quantities, (std::vector<std::string>{"sigma", "sliding_fraction", "gdot"}));
  ASSERT_NE(fields.quantity("sliding_fraction"), nullptr);
  for (double f : *fields.quantity("sliding_fraction")) EXPECT_TRUE(f >= 0.0 && f <= 1.0) << f;
  EXPECT_EQ(rheochaos::io::find_attribute(fields.attributes, "phi"), rheochaos::io::AttributeValue(0.8));
  EXPECT_EQ(rheochaos::io::find_attribute(fields.attributes, "particles"),
            rheochaos::io::AttributeValue(std::int64_t{300}));
  EXPECT_EQ(rheochaos::io::find_attribute(maps.attributes, "rate"), rheochaos::io::AttributeValue(0.02));
  const auto* sigma = maps.quantity("sigma_xy");
  const auto* pressure = maps.quantity("pressure");
  ASSERT_TRUE(sigma && pressure);
  // cell centres span the box; the last map's mean pressure is that of a compressed packing
  EXPECT_GT(maps.x.front(), 0.0);
  EXPECT_LT(maps.x.front(), maps.x.back());
  double mean_p = 0.0, abs_s = 0.0;
  const std::size_t cells = 49, last = maps.maps() - 1;
  for (std::size_t c = 0; c < cells; ++c) {
    mean_p += (*pressure)[last * cells + c] / static_cast<double>(cells);
    abs_s += std::fabs((*sigma)[last * cells + c]);
    ASSERT_TRUE(std::isfinite((*sigma)[last * cells + c]));
  }
  EXPECT_GT(mean_p, 0.0);
  EXPECT_GT(abs_s, 0.0);
  const auto format = rheochaos::io::find_attribute(maps.attributes, "command");
  ASSERT_TRUE(format.has_value());
  EXPECT_EQ(rheochaos::io::to_text(*format), "dem shear");
  // the plotting script draws a frame of it (skipped without h5py/matplotlib)
  if (run_shell("/usr/bin/python3 -c 'import h5py, matplotlib'").exit_code == 0) {
    const auto plot = run_shell("/usr/bin/python3 " + std::string(RHEOCHAOS_SOURCE_DIR) +
                                "/python/rheochaos_plot/dem_plots.py map " + out.string() + " 1");
    EXPECT_EQ(plot.exit_code, 0) << plot.err;
    EXPECT_TRUE(std::filesystem::exists(out / "stress_map_1.png")) << plot.out << plot.err;
  }
  // --map-cells without field times is refused
  const auto r = run_shell(cli + " dem shear --particles 300 --map-cells 7 --output " + (dir / "bad").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
  std::filesystem::remove_all(dir);
}

TEST(DemCli, FlowCurvesByRateAndByStress) {
  const auto dir = temp_dir("dem-flowcurve");
  const auto rate = run_json("dem flowcurve --particles 300 --rates 0.01 0.04 --strain 0.6 --transient 0.2 --threads 1 "
                             "--output " +
                             (dir / "r").string());
  ASSERT_EQ(rate["points"].size(), 2u);
  const double s1 = rate["points"][0]["sigma_xy"].get<double>();
  const double s2 = rate["points"][1]["sigma_xy"].get<double>();
  EXPECT_GT(s1, 0.0);
  EXPECT_GT(s2, s1);  // shear thickening in the inertial regime: sigma grows with the rate
  EXPECT_TRUE(std::filesystem::exists(dir / "r" / "flowcurve.csv"));
  const auto stress = run_json("dem flowcurve --particles 300 --sigmas 0.005 0.02 --time-per-point 150 --threads 1 "
                               "--output " +
                               (dir / "s").string());
  ASSERT_EQ(stress["points"].size(), 2u);
  for (const auto& p : stress["points"]) {
    EXPECT_NEAR(p["sigma_xy"].get<double>(), p["sigma_imposed"].get<double>(), 0.15 * p["sigma_imposed"].get<double>());
  }
  EXPECT_GT(stress["points"][1]["rate"].get<double>(), stress["points"][0]["rate"].get<double>());
  std::filesystem::remove_all(dir);
}

TEST(DemCli, ResumedFlowCurveIsBitForBitTheUninterruptedOne) {
  const auto dir = temp_dir("dem-flowcurve-resume");
  const std::string common = "dem flowcurve --particles 200 --phi 0.8 --rates 0.02 0.05 0.1 --strain 0.3 "
                             "--transient 0.1 --blocks 4 --sample-every 5 --seed 4 --threads 1";
  const auto a = (dir / "a").string(), b = (dir / "b").string();
  const auto full = run_json(common + " --output " + a);
  ASSERT_EQ(full["points"].size(), 3u);
  const auto first = run_json(common + " --output " + b + " --stop-after 1", 130);
  ASSERT_TRUE(first.value("stopped", false));
  ASSERT_EQ(first["points"].size(), 1u);
  ASSERT_TRUE(std::filesystem::exists(dir / "b" / "checkpoint.h5"));
  const auto second = run_json(common + " --output " + b + " --resume --stop-after 2", 130);  // resumed twice
  ASSERT_EQ(second["points"].size(), 2u);
  const auto resumed = run_json(common + " --output " + b + " --resume");
  ASSERT_FALSE(resumed["resumed_from"].is_null());
  EXPECT_FALSE(resumed.value("stopped", true));
  EXPECT_EQ(full["state_hash"], resumed["state_hash"]);
  ASSERT_EQ(resumed["points"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    for (const char* key : {"rate", "sigma_xy", "sigma_err", "pressure", "pressure_err", "sigma_xy_contact",
                            "coordination", "sliding_fraction", "samples", "steps"}) {
      EXPECT_EQ(full["points"][k][key], resumed["points"][k][key]) << "point " << k << " " << key;
    }
  }
  const auto rows = [](const std::filesystem::path& p) {
    std::string out, line;
    std::istringstream in(rheochaos::testing::slurp(p));
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] != '#') out += line + "\n";
    }
    return out;
  };
  const auto rows_a = rows(dir / "a" / "flowcurve.csv");
  EXPECT_EQ(std::count(rows_a.begin(), rows_a.end(), '\n'), 4);  // header + 3 points
  EXPECT_EQ(rows_a, rows(dir / "b" / "flowcurve.csv"));
  // a different run refuses the checkpoint, naming the parameter
  for (const auto& [changed, name] : {std::pair<std::string, std::string>{"--strain 0.3", "strain"},
                                      {"--rates 0.02 0.05 0.1", "rates"}}) {
    std::string args = common;
    args.replace(args.find(changed), changed.size(), name == "strain" ? "--strain 0.4" : "--rates 0.02 0.06 0.1");
    const auto other = run_shell(cli + " " + args + " --output " + b + " --resume");
    EXPECT_EQ(other.exit_code, 2) << other.err;
    EXPECT_NE(other.err.find(name + " = "), std::string::npos) << other.err;
    EXPECT_EQ(other.err_lines(), 1) << other.err;
  }
  std::filesystem::remove_all(dir);
}

// SIGINT during a long shear run: exit 130, a checkpoint and where it is on stderr; --resume
// (extending the run a little beyond where it stopped) ends in the state of a run that was
// never interrupted.
TEST(DemCli, SigintCheckpointsAShearRunAndResumeContinuesBitForBit) {
  const auto dir = temp_dir("dem-sigint");
  const std::string common = "dem shear --particles 300 --phi 0.8 --rate 0.02 --transient 0.01 --seed 5 --threads 1";
  const auto out = dir / "run";
  const int code = interrupt(common + " --strain 100 --output " + out.string(), dir,
                             rows_written(out / "time_series.csv", 3), "INT");
  ASSERT_EQ(code, 130) << rheochaos::testing::slurp(dir / "cli.err");
  const auto err = rheochaos::testing::slurp(dir / "cli.err");
  EXPECT_NE(err.find("stopped at strain"), std::string::npos) << err;
  EXPECT_NE(err.find("checkpoint written to " + (out / "checkpoint.h5").string()), std::string::npos) << err;
  const auto stopped = nlohmann::json::parse(rheochaos::testing::slurp(out / "summary.json"));
  ASSERT_TRUE(stopped["stopped"].get<bool>());
  const double reached = stopped["strain"].get<double>();
  ASSERT_GT(reached, 0.0);
  ASSERT_LT(reached, 100.0);
  const std::string strain = " --strain " + std::to_string(std::ceil((reached + 0.05) * 100.0) / 100.0);
  const auto resumed = run_json(common + strain + " --output " + out.string() + " --resume");
  EXPECT_EQ(resumed["resumed_from"].get<double>(), reached);
  const auto full = run_json(common + strain);
  EXPECT_EQ(full["state_hash"], resumed["state_hash"]);
  EXPECT_EQ(full["sigma_xy"], resumed["sigma_xy"]);
  std::filesystem::remove_all(dir);
}

// SIGTERM during stress control: exit 143, checkpoint; resumed beyond the stop = uninterrupted,
// time series included.
TEST(DemCli, SigtermCheckpointsAStressRunAndResumeContinuesBitForBit) {
  const auto dir = temp_dir("dem-sigterm");
  const std::string common = "dem stress --particles 300 --sigma 0.02 --seed 2 --threads 1";
  const auto out = dir / "run";
  const int code = interrupt(common + " --t-end 100000 --output " + out.string(), dir,
                             rows_written(out / "time_series.csv", 3), "TERM");
  ASSERT_EQ(code, 143) << rheochaos::testing::slurp(dir / "cli.err");
  EXPECT_NE(rheochaos::testing::slurp(dir / "cli.err").find("checkpoint written to"), std::string::npos);
  const double reached = nlohmann::json::parse(rheochaos::testing::slurp(out / "summary.json"))["t_end"].get<double>();
  const std::string t_end = " --t-end " + std::to_string(std::ceil(reached + 3.0));
  const auto resumed = run_json(common + t_end + " --output " + out.string() + " --resume");
  const auto full = run_json(common + t_end + " --output " + (dir / "full").string());
  EXPECT_EQ(full["state_hash"], resumed["state_hash"]);
  EXPECT_EQ(full["mean_gdot"], resumed["mean_gdot"]);
  EXPECT_EQ(data_rows(dir / "full" / "time_series.csv"), data_rows(out / "time_series.csv"));
  std::filesystem::remove_all(dir);
}

// SIGINT within the first point of a flow curve: exit 130 with a checkpoint inside the point,
// which --resume accepts and continues from.
TEST(DemCli, SigintCheckpointsAFlowCurveWithinAPoint) {
  const auto dir = temp_dir("dem-sigint-flow");
  const auto out = dir / "run";
  const std::string args = "dem flowcurve --particles 200 --rates 0.001 0.01 --strain 20 --transient 0.1 --seed 4 "
                           "--threads 1 --output " + out.string();
  ASSERT_EQ(interrupt(args, dir, handlers_installed_then(1), "INT"), 130) << rheochaos::testing::slurp(dir / "cli.err");
  const auto first = nlohmann::json::parse(rheochaos::testing::slurp(out / "summary.json"));
  EXPECT_TRUE(first["stopped"].get<bool>());
  EXPECT_EQ(first["points"].size(), 0u);
  ASSERT_TRUE(std::filesystem::exists(out / "checkpoint.h5"));
  ASSERT_EQ(interrupt(args + " --resume", dir, handlers_installed_then(0.5), "INT"), 130) << rheochaos::testing::slurp(dir / "cli.err");
  const auto second = nlohmann::json::parse(rheochaos::testing::slurp(out / "summary.json"));
  EXPECT_EQ(second["resumed_from"].get<double>(), first["strain"].get<double>());
  EXPECT_GT(second["strain"].get<double>(), first["strain"].get<double>());
  std::filesystem::remove_all(dir);
}

// The remaining long runs — stress by rate feedback and the stress scan — also checkpoint on
// SIGINT without --checkpoint-time and say where; a resume shorter than what was reached (or
// another scan) is refused saying so.
TEST(DemCli, SigintCheckpointsFeedbackAndStressScanRuns) {
  const auto dir = temp_dir("dem-sigint-feedback");
  const std::string runs[] = {
      "dem stress --particles 200 --sigma 0.02 --feedback-time 2 --t-end 100000 --seed 2 --threads 1",
      "dem flowcurve --particles 200 --sigmas 0.01 0.02 --time-per-point 100000 --seed 2 --threads 1"};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto out = dir / std::to_string(k);
    ASSERT_EQ(interrupt(runs[k] + " --output " + out.string(), dir, handlers_installed_then(1), "INT"), 130)
        << rheochaos::testing::slurp(dir / "cli.err");
    const auto err = rheochaos::testing::slurp(dir / "cli.err");
    EXPECT_NE(err.find("checkpoint written to " + (out / "checkpoint.h5").string()), std::string::npos) << err;
    EXPECT_TRUE(std::filesystem::exists(out / "checkpoint.h5"));
  }
  const auto shorter = run_shell(cli + " " + runs[0].substr(0, runs[0].find(" --t-end")) + " --t-end 1 --seed 2 "
                                 "--threads 1 --resume --output " + (dir / "0").string());
  EXPECT_EQ(shorter.exit_code, 2);
  EXPECT_NE(shorter.err.find("beyond its t_end 1"), std::string::npos) << shorter.err;
  const auto fewer = run_shell(cli + " dem flowcurve --particles 200 --sigmas 0.01 --time-per-point 100000 --seed 2 "
                               "--threads 1 --resume --output " + (dir / "1").string());
  EXPECT_EQ(fewer.exit_code, 2);
  EXPECT_NE(fewer.err.find("sigmas = 0.01 0.02 there, 0.01 here"), std::string::npos) << fewer.err;
  std::filesystem::remove_all(dir);
}

// The stress scan checkpoints after every point and --resume continues it bit for bit.
TEST(DemCli, ResumedStressScanIsBitForBitTheUninterruptedOne) {
  const auto dir = temp_dir("dem-sigma-resume");
  const std::string common = "dem flowcurve --particles 200 --sigmas 0.005 0.01 0.02 --time-per-point 30 --blocks 4 "
                             "--seed 4 --threads 1";
  const auto full = run_json(common + " --output " + (dir / "a").string());
  const auto first = run_json(common + " --output " + (dir / "b").string() + " --stop-after 1", 130);
  ASSERT_EQ(first["points"].size(), 1u);
  const auto resumed = run_json(common + " --output " + (dir / "b").string() + " --resume");
  ASSERT_EQ(resumed["points"].size(), 3u);
  EXPECT_EQ(full["state_hash"], resumed["state_hash"]);
  for (std::size_t k = 0; k < 3; ++k) {
    for (const char* key : {"rate", "rate_err", "sigma_xy", "sigma_err", "sigma_imposed", "samples", "steps"}) {
      EXPECT_EQ(full["points"][k][key], resumed["points"][k][key]) << "point " << k << " " << key;
    }
  }
  EXPECT_EQ(data_rows(dir / "a" / "flowcurve.csv"), data_rows(dir / "b" / "flowcurve.csv"));
  std::filesystem::remove_all(dir);
}

// dem shear writes the shared time series (plus the DEM's columns): the model's reader and
// dem_plots.py series take it; mean_gdot is the imposed rate.
TEST(DemCli, ShearWritesTheSharedTimeSeries) {
  const auto dir = temp_dir("dem-shear-series");
  const auto j = run_json("dem shear --particles 300 --rate 0.02 --strain 0.3 --transient 0.1 --seed 3 --threads 1 "
                          "--output " + dir.string());
  const auto rows = rheochaos::io::read_time_series(dir / "time_series.csv");
  ASSERT_EQ(rows.size(), 16u);  // steps 0, 20, …, 300
  for (const auto& r : rows) EXPECT_EQ(r.mean_gdot, 0.02);
  EXPECT_EQ(rows.back().steps, 300.0);
  const auto strain = csv_column(dir / "time_series.csv", "strain");
  const auto sigma = csv_column(dir / "time_series.csv", "sigma_xy");
  ASSERT_EQ(strain.size(), rows.size());
  EXPECT_NEAR(strain.back(), 0.3, 1e-9);
  EXPECT_EQ(sigma.back(), rows.back().sigma_max);
  EXPECT_EQ(j["mean_gdot"].get<double>(), 0.02);
  EXPECT_EQ(j["std_gdot"].get<double>(), 0.0);
  const auto meta = rheochaos::io::read_csv_metadata(dir / "time_series.csv");
  const auto has = [&](const std::string& key) {
    return std::any_of(meta.begin(), meta.end(), [&](const auto& m) { return m.first == key; });
  };
  EXPECT_TRUE(has("phi") && has("rate") && has("command") && has("columns"));
  if (run_shell("/usr/bin/python3 -c 'import matplotlib'").exit_code == 0) {
    const auto plot = run_shell("/usr/bin/python3 " + std::string(RHEOCHAOS_SOURCE_DIR) +
                                "/python/rheochaos_plot/dem_plots.py series " + dir.string());
    EXPECT_EQ(plot.exit_code, 0) << plot.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "gamma_dot.png"));
  }
  std::filesystem::remove_all(dir);
}

TEST(DemCli, FlowCurvesByRateAndByStressShareOneLayout) {
  const auto dir = temp_dir("dem-flow-layout");
  (void)run_json("dem flowcurve --particles 200 --rates 0.02 0.05 --strain 0.2 --transient 0.05 --blocks 4 --threads 1 "
                 "--output " + (dir / "r").string());
  (void)run_json("dem flowcurve --particles 200 --sigmas 0.01 --time-per-point 20 --blocks 4 --threads 1 --output " +
                 (dir / "s").string());
  const auto header = [](const std::filesystem::path& p) {
    const auto rows = data_rows(p);
    return rows.substr(0, rows.find('\n'));
  };
  EXPECT_EQ(header(dir / "r" / "flowcurve.csv"), header(dir / "s" / "flowcurve.csv"));
  EXPECT_EQ(header(dir / "r" / "flowcurve.csv").rfind("rate,rate_err,sigma_xy,sigma_err,", 0), 0u);
  for (const auto& [sub, control] : {std::pair<std::string, std::string>{"r", "rate"}, {"s", "stress"}}) {
    const auto text = rheochaos::testing::slurp(dir / sub / "flowcurve.csv");
    EXPECT_NE(text.find("# phi: 0.8\n"), std::string::npos) << sub;
    EXPECT_NE(text.find("# control: " + control + "\n"), std::string::npos) << sub;
    EXPECT_NE(text.find("# measures: "), std::string::npos) << sub;
  }
  const auto rate = csv_column(dir / "r" / "flowcurve.csv", "rate");
  ASSERT_EQ(rate.size(), 2u);
  EXPECT_EQ(rate[1], 0.05);
  EXPECT_EQ(csv_column(dir / "s" / "flowcurve.csv", "sigma_imposed").at(0), 0.01);
  std::filesystem::remove_all(dir);
}

TEST(DemCli, ErrorBarThatCannotBeComputedSaysWhy) {
  const auto r = run_shell(cli + " dem shear --particles 200 --rate 0.02 --strain 0.3 --transient 0.1 --sample-every 50 "
                                 "--blocks 10 --threads 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["sigma_err"].is_null());
  ASSERT_TRUE(j.contains("sigma_err_why"));
  EXPECT_NE(j["sigma_err_why"].get<std::string>().find("fewer than the 10 blocks"), std::string::npos);
  EXPECT_NE(r.err.find("warning: no error bar for sigma_xy"), std::string::npos) << r.err;
  EXPECT_EQ(j["gdot_err"].get<double>(), 0.0);  // the imposed rate has no error, whatever the blocks
  EXPECT_FALSE(j.contains("gdot_err_why"));
}

TEST(DemCli, ResumeBelowTheTimeReachedSaysSo) {
  const auto dir = temp_dir("dem-resume-short");
  const std::string common = "dem stress --particles 200 --sigma 0.02 --seed 2 --threads 1 --output " + dir.string();
  (void)run_json(common + " --t-end 10");
  const auto shorter = run_shell(cli + " " + common + " --t-end 5 --resume");
  EXPECT_EQ(shorter.exit_code, 2);
  EXPECT_NE(shorter.err.find("beyond the run's t_end 5"), std::string::npos) << shorter.err;
  const auto same = run_json(common + " --t-end 10 --resume");  // complete already: nothing to do
  EXPECT_FALSE(same["stopped"].get<bool>());
  EXPECT_EQ(same["resumed_from"], same["t_end"]);
  std::filesystem::remove_all(dir);
}

// A checkpoint of the positional layout of rheochaos 0.1 is refused with that reason.
TEST(DemCli, OldPositionalCheckpointIsRefusedWithTheReason) {
  const auto dir = temp_dir("dem-old-checkpoint");
  rheochaos::io::Checkpoint old;
  old.state = {0.5};
  old.arrays = {{"y", {0.5}}, {"scalars", std::vector<double>(16, 0.0)}};
  old.parameters = {{"particles", "300"}, {"phi", "0.8"}, {"rate", "0.02"}};
  rheochaos::io::save_checkpoint(dir / "checkpoint.h5", old);
  const auto r = run_shell(cli + " dem shear --particles 300 --output " + dir.string() + " --resume");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("positional DEM layout of rheochaos 0.1"), std::string::npos) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  std::filesystem::remove_all(dir);
}

// A stress step from the command line: the applied stress of the time series changes at t_change.
TEST(DemCli, StressStepDriveReachesTheTimeSeries) {
  const auto dir = temp_dir("dem-stress-step");
  const auto j = run_json("dem stress --particles 300 --seed 2 --threads 1 --drive step --sigma 0.01 --sigma-final 0.03 "
                          "--t-change 15 --t-end 40 --output " + dir.string());
  EXPECT_EQ(j["sigma"].get<std::string>().find("step 0.01"), 0u) << j["sigma"];
  const auto t = csv_column(dir / "time_series.csv", "t");
  const auto applied = csv_column(dir / "time_series.csv", "sigma_imposed");
  ASSERT_EQ(t.size(), applied.size());
  ASSERT_GT(t.size(), 30u);
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(applied[k], t[k] < 15.0 ? 0.01 : 0.03) << t[k];
  EXPECT_EQ(j["sigma_imposed"].get<double>(), 0.03);  // averaged over t >= t_end/2 = 20, all after the step
  std::filesystem::remove_all(dir);
}

// Debian's LAMMPS on the exported deck and our DEM on the same packing give the same mean shear
// stress within statistical error.
TEST(DemLammps, ExportedDeckAgreesWithOwnDem) {
  if (!std::filesystem::exists("/usr/bin/lmp")) GTEST_SKIP() << "Debian's lammps not installed";
  const auto dir = temp_dir("dem-lammps");
  const std::string sys = "--particles 500 --phi 0.8 --seed 3 --rate 0.05 --strain 3";
  const auto ex = run_json("dem export-lammps " + sys + " --thermo-every 20 --output " + (dir / "lx").string());
  ASSERT_TRUE(ex.contains("input"));
  const auto lmp = run_shell("cd " + (dir / "lx").string() + " && /usr/bin/lmp -in in.dem -log log.lammps");
  ASSERT_EQ(lmp.exit_code, 0) << lmp.out << lmp.err;
  const auto lj = run_json("dem lammps-thermo " + (dir / "lx" / "log.lammps").string() +
                           " --transient 0.5 --blocks 5 --output " + (dir / "thermo").string());
  // the shared time-series format, readable by the spectrum/fitting tools
  const auto series = rheochaos::testing::slurp(dir / "thermo" / "time_series.csv");
  EXPECT_NE(series.find("t,mean_gdot,wall_velocity"), std::string::npos);
  EXPECT_NE(series.find("0.05"), std::string::npos);  // d(strain)/dt = the rate
  const auto own = run_json("dem shear --input " + (dir / "lx" / "configuration.txt").string() +
                            " --rate 0.05 --strain 3 --transient 0.5 --sample-every 20 --blocks 5 --threads 1");
  const double a = lj["sigma_xy_contact"].get<double>();
  const double ea = lj["sigma_xy_contact_err"].get<double>();
  const double b = own["sigma_xy_contact"].get<double>();
  const double eb = own["sigma_err"].get<double>();
  EXPECT_GT(a, 0.0);
  EXPECT_GT(b, 0.0);
  EXPECT_LT(std::fabs(a - b), 3.0 * std::sqrt(ea * ea + eb * eb)) << "LAMMPS " << a << " +- " << ea << ", own " << b
                                                                   << " +- " << eb;
  std::filesystem::remove_all(dir);
}

// The exported stress-control deck (frozen bottom, rigid top wall pushed by sigma*lx) run by
// Debian's LAMMPS gives the strain rate of our own walls run within the scatter of these short
// runs (the decks differ in m_eff of wall contacts, see lammps.hpp).
TEST(DemLammps, ExportedStressControlDeckFlowsLikeOwnDem) {
  if (!std::filesystem::exists("/usr/bin/lmp")) GTEST_SKIP() << "Debian's lammps not installed";
  const auto dir = temp_dir("dem-lammps-walls");
  const std::string sys = "--particles 400 --phi 0.8 --seed 2 --sigma 0.02 --t-end 200";
  (void)run_json("dem export-lammps " + sys + " --thermo-every 20 --output " + (dir / "lw").string());
  const auto lmp = run_shell("cd " + (dir / "lw").string() + " && /usr/bin/lmp -in in.dem -log log.lammps");
  ASSERT_EQ(lmp.exit_code, 0) << lmp.out << lmp.err;
  (void)run_json("dem lammps-thermo " + (dir / "lw" / "log.lammps").string() + " --output " + (dir / "th").string());
  std::istringstream in(rheochaos::testing::slurp(dir / "th" / "time_series.csv"));
  std::string line;
  double sum = 0.0;
  int n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    const double t = std::stod(line);
    const double gdot = std::stod(line.substr(line.find(',') + 1));
    if (t >= 100.0) {
      sum += gdot;
      ++n;
    }
  }
  ASSERT_GT(n, 10);
  const double lammps = sum / n;
  const auto own = run_json("dem stress " + sys + " --threads 1");
  const double ours = own["mean_gdot"].get<double>();
  EXPECT_GT(lammps, 0.0);
  EXPECT_NEAR(lammps, ours, 0.3 * ours) << "LAMMPS " << lammps << ", own " << ours;
  std::filesystem::remove_all(dir);
}

// The stress-step deck (export-lammps --sigma-final --t-change, the Γ fit's experiment) runs in
// Debian's LAMMPS as one run whose imposed stress switches at t_change, and the wall responds.
TEST(DemLammps, ExportedStressStepDeckStepsTheStress) {
  if (!std::filesystem::exists("/usr/bin/lmp")) GTEST_SKIP() << "Debian's lammps not installed";
  const auto dir = temp_dir("dem-lammps-step");
  (void)run_json("dem export-lammps --particles 100 --phi 0.8 --seed 2 --sigma 0.01 --sigma-final 0.03 --t-change 10 "
                 "--t-end 20 --thermo-every 20 --output " + (dir / "ls").string());
  const auto lmp = run_shell("cd " + (dir / "ls").string() + " && /usr/bin/lmp -in in.dem -log log.lammps");
  ASSERT_EQ(lmp.exit_code, 0) << lmp.out << lmp.err;
  (void)run_json("dem lammps-thermo " + (dir / "ls" / "log.lammps").string() + " --output " + (dir / "th").string());
  const auto t = csv_column(dir / "th" / "time_series.csv", "t");
  const auto imposed = csv_column(dir / "th" / "time_series.csv", "sigma_imposed");
  const auto gdot = csv_column(dir / "th" / "time_series.csv", "mean_gdot");
  ASSERT_EQ(t.size(), 21u);
  ASSERT_EQ(imposed.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_EQ(imposed[k], t[k] < 10.0 ? 0.01 : 0.03) << t[k];
  EXPECT_GT(gdot.back() - gdot[10], 2.0 * (gdot[10] - gdot[5]));  // accelerates faster after the step
  std::filesystem::remove_all(dir);
}

// The DEM runs share the model's start rules (io::RunDirectory): a new run into a directory
// that holds one is refused without touching it; --force starts over.
TEST(DemCli, ExistingRunDirectoryNeedsResumeOrForce) {
  const auto dir = temp_dir("dem-existing");
  const std::string common = "dem shear --particles 200 --rate 0.02 --strain 0.1 --transient 0.05 --threads 1 --output " +
                             dir.string();
  (void)run_json(common + " --seed 3");
  const auto series = rheochaos::testing::slurp(dir / "time_series.csv");
  const auto again = run_shell(cli + " " + common + " --seed 4");
  EXPECT_EQ(again.exit_code, 2) << again.err;
  EXPECT_EQ(again.err_lines(), 1) << again.err;
  EXPECT_NE(again.err.find("already holds a run"), std::string::npos) << again.err;
  EXPECT_EQ(rheochaos::testing::slurp(dir / "time_series.csv"), series);
  const auto forced = run_json(common + " --seed 4 --force");
  EXPECT_FALSE(forced["stopped"].get<bool>());
  EXPECT_NE(rheochaos::testing::slurp(dir / "time_series.csv"), series);
  std::filesystem::remove_all(dir);
}

// `rheochaos fit flowcurve` as a user meets it: DEM flow-curve files in, the JSON fields the
// issue names out, a model file every model command reads back, and bad files refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <iterator>
#include <random>
#include <span>
#include <string>

#include "rheochaos/fit/step_response.hpp"
#include "rheochaos/fit/stress_run.hpp"
#include "rheochaos/io/time_series_writer.hpp"
#include "rheochaos/model/flow_curve.hpp"
#include "rheochaos/model/packing_law.hpp"
#include "rheochaos/recording/flow_curve_file.hpp"
#include "run_process.hpp"

using nlohmann::json;
using rheochaos::model::FlowCurve;
using rheochaos::testing::run_shell;
using rheochaos::testing::temp_dir;

namespace {

const std::string cli = RHEOCHAOS_CLI_PATH;

// Data units differ from the model's: b = 2, c = 0.5, so σ = (b/c) σ', γ̇ = (b²/c) γ̇' and
// a = a' b^{3/2}/√c = 4 a' for the package's default law a'(φ).
constexpr double b_data = 2.0, c_data = 0.5;
double a_data(double phi) { return 4.0 * rheochaos::model::PowerLawPacking::paper_default().a(phi); }

// σ on the flowing branch at an imposed rate (the curve is monotonic below φ_c).
double stress_at(const FlowCurve& fc, double rate) {
  double lo = 1e-12, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fc.strain_rate(mid) < rate ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A DEM rate scan's flowcurve.csv, written by the DEM's own writer: rates imposed, σ measured
// with 1 % errors.
std::filesystem::path dem_flow_curve(const std::filesystem::path& dir, double phi, unsigned seed) {
  const FlowCurve fc{a_data(phi), b_data, c_data};
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<rheochaos::dem::SteadyState> points;
  for (int i = 0; i < 14; ++i) {
    rheochaos::dem::SteadyState p;
    p.gamma_dot.mean = 1e-3 * std::pow(10.0, 3.0 * i / 13.0);
    p.gamma_dot.error = 0.0;
    const double sigma = stress_at(fc, p.gamma_dot.mean);
    p.sigma_xy.error = 0.01 * sigma;
    p.sigma_xy.mean = sigma + p.sigma_xy.error * normal(rng);
    points.push_back(p);
  }
  const auto path = dir / ("flowcurve_" + std::to_string(phi) + ".csv");
  rheochaos::recording::write_flow_curve(path, points, rheochaos::dem::Protocol::rate_scan,
                                         {{"phi", std::to_string(phi)}});
  return path;
}

rheochaos::testing::ProcessResult rheochaos_run(const std::string& args) { return run_shell(cli + " " + args); }

json run_json(const std::string& args) {
  const auto result = rheochaos_run(args + " --json");
  EXPECT_EQ(result.exit_code, 0) << args << "\n" << result.err;
  return json::parse(result.out);
}

}  // namespace

TEST(CliFit, FlowCurvesOfFourPackingsGiveTheLawAndAModelFileThatCommandsReadBack) {
  const auto dir = temp_dir("fit");
  const std::vector<double> phis{0.77, 0.78, 0.785, 0.79};
  std::string files;
  for (std::size_t k = 0; k < phis.size(); ++k) {
    files.append(" ").append(dem_flow_curve(dir, phis[k], 40 + static_cast<unsigned>(k)).string());
  }
  const auto j = run_json("fit flowcurve" + files + " --output " + (dir / "fit").string());
  ASSERT_EQ(j.at("a").size(), 4u);
  for (std::size_t k = 0; k < phis.size(); ++k) {
    EXPECT_NEAR(j["phi"][k].get<double>(), phis[k], 1e-12);
    EXPECT_NEAR(j["a"][k].get<double>(), a_data(phis[k]), 4 * j["a_err"][k].get<double>()) << k;
  }
  EXPECT_NEAR(j.at("b").get<double>(), b_data, 4 * j.at("b_err").get<double>());
  EXPECT_NEAR(j.at("c").get<double>(), c_data, 4 * j.at("c_err").get<double>());
  EXPECT_NEAR(j.at("sigma_c").get<double>(), b_data / (6 * c_data), 4 * j.at("sigma_c_err").get<double>());
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_LT(j.at("chi2_dof").get<double>(), 2.0);
  EXPECT_NEAR(j.at("phi_c").get<double>(), 0.795, 4 * j.at("phi_c_err").get<double>());
  EXPECT_NEAR(j.at("phi_eta").get<double>(), 0.819, 4 * j.at("phi_eta_err").get<double>());
  EXPECT_NEAR(j.at("stress_unit").get<double>(), j["b"].get<double>() / j["c"].get<double>(), 1e-12);
  ASSERT_TRUE(std::filesystem::exists(dir / "fit" / "residuals.csv"));
  ASSERT_TRUE(std::filesystem::exists(dir / "fit" / "fit.json"));

  // The model file: b = c = 1 and the fitted law, read by every model command.
  const auto model = (dir / "fit" / "model.toml").string();
  const auto diagram = run_json("phase-diagram --phi-points 5 --config " + model);
  EXPECT_NEAR(diagram.at("phi_c").get<double>(), j.at("phi_c").get<double>(), 1e-9);
  EXPECT_NEAR(diagram.at("phi_eta").get<double>(), j.at("phi_eta").get<double>(), 1e-9);
  const auto curve = run_json("flowcurve --phi 0.78 --points 3 --config " + model);
  EXPECT_EQ(curve.at("b").get<double>(), 1.0);
  EXPECT_NEAR(curve.at("a").get<double>(), j["a_model"][1].get<double>(),
              4 * j["a_err"][1].get<double>() * j["a_model"][1].get<double>() / j["a"][1].get<double>());
  const auto run = rheochaos_run("integrate --config " + model + " --phi 0.78 --sigma 1 --length 2 --points 16 "
                                 "--t-end 0.01 --perturbation none --output " + (dir / "run").string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::filesystem::remove_all(dir);
}

TEST(CliFit, OneFileGivesAConstantLawAndPlainCsvColumnsAreRead) {
  const auto dir = temp_dir("fit1");
  const auto plain = dir / "plain.csv";
  {
    std::ofstream out(plain);
    out << "# measured elsewhere\nsigma,gdot,gdot_err\n";
    out.precision(17);
    const FlowCurve fc{0.7, 1.0, 1.0};
    for (int i = 0; i < 12; ++i) {
      const double sigma = 0.05 * std::pow(40.0, i / 11.0);
      out << sigma << "," << fc.strain_rate(sigma) << "," << 0.02 * fc.strain_rate(sigma) << "\n";
    }
  }
  const auto j = run_json("fit flowcurve " + plain.string() + " --phi 0.8 --output " + (dir / "fit").string());
  EXPECT_NEAR(j["a"][0].get<double>(), 0.7, 1e-8);
  EXPECT_NEAR(j["b"].get<double>(), 1.0, 1e-8);
  EXPECT_EQ(j["phi"][0].get<double>(), 0.8);
  EXPECT_EQ(j.count("phi_c"), 0u);  // no law from one packing
  const auto curve = run_json("flowcurve --phi 0.5 --points 3 --config " + (dir / "fit" / "model.toml").string());
  EXPECT_EQ(curve.at("a").get<double>(), j["a_model"][0].get<double>());
  std::filesystem::remove_all(dir);
}

TEST(CliFit, JammedPointsFromAColumnOrByRateAreConstraints) {
  // An s-shaped curve (a = 0.3, b = c = 1: g < 0 for σ in about (0.116, 0.619)) with three
  // points at rest inside the window: flagged by a `jammed` column, or found by --jammed-below.
  const auto dir = temp_dir("fitjam");
  const FlowCurve fc{0.3, 1.0, 1.0};
  for (const bool column : {true, false}) {
    const auto file = dir / (column ? "column.csv" : "rate.csv");
    std::ofstream out(file);
    out.precision(17);
    out << "sigma,gdot,gdot_err" << (column ? ",jammed" : "") << "\n";
    for (double sigma : {0.01, 0.02, 0.04, 0.07, 0.2, 0.35, 0.5, 0.8, 1.1, 1.5, 2.0}) {
      const bool jammed = fc.strain_rate(sigma) < 0.0;
      out << sigma << "," << (jammed ? 0.0 : fc.strain_rate(sigma)) << "," << (jammed ? 0.0 : 0.02 * fc.strain_rate(sigma))
          << (column ? (jammed ? ",1" : ",0") : "") << "\n";
    }
    out.close();
    const auto j = run_json("fit flowcurve " + file.string() + " --phi 0.81" + (column ? "" : " --jammed-below 1e-9") +
                            " --output " + (dir / file.stem()).string());
    EXPECT_EQ(j.at("points"), 8);
    ASSERT_EQ(j.at("constraints").size(), 3u);
    EXPECT_EQ(j.at("active_constraints"), 0);
    EXPECT_NEAR(j["a"][0].get<double>(), 0.3, 1e-6);
    for (const auto& k : j.at("constraints")) EXPECT_LT(k.at("g").get<double>(), 0.0);
    std::ifstream residuals(dir / file.stem() / "residuals.csv");
    std::string text((std::istreambuf_iterator<char>(residuals)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("residual,jammed"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

TEST(CliFit, BadFilesAndOptionsGetOneLineAndExitTwo) {
  const auto dir = temp_dir("fitbad");
  const auto good = dem_flow_curve(dir, 0.78, 1);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::vector<std::pair<std::string, std::string>> cases{
      {"fit flowcurve " + write("cols.csv", "x,y\n1,2\n3,4\n"), "no stress column"},
      {"fit flowcurve " + write("few.csv", "sigma,gdot\n0.1,0.2\n0.3,0.4\n"), "2 points for 3 parameters"},
      {"fit flowcurve " + write("nan.csv", "sigma,gdot,sigma_err\n0.1,0.2,nan\n0.3,0.4,0.01\n0.5,0.7,0.01\n0.6,0.9,0.1\n"),
       "sigma error = nan"},
      {"fit flowcurve " + write("neg.csv", "sigma,gdot\n-0.1,0.2\n0.3,0.4\n0.5,0.7\n0.6,0.9\n"), "sigma = -0.1"},
      {"fit flowcurve " + good.string() + " --phi 0.7 --phi 0.8", "--phi given 2 times for 1 files"},
      {"fit flowcurve " + good.string() + " --density -1", "density = -1"},
      {"fit flowcurve " + (dir / "missing.csv").string(), "missing.csv"},
  };
  for (const auto& [args, mention] : cases) {
    const auto result = rheochaos_run(args);
    EXPECT_EQ(result.exit_code, 2) << args << "\n" << result.err;
    EXPECT_EQ(result.err_lines(), 1) << args << "\n" << result.err;
    EXPECT_NE(result.err.find(mention), std::string::npos) << args << "\n" << result.err;
  }
  const auto dropped = rheochaos_run("fit flowcurve " + (dir / "nan.csv").string() + " --drop-unestimated --json");
  EXPECT_EQ(dropped.exit_code, 0) << dropped.err;
  EXPECT_NE(dropped.err.find("dropped 1 point(s)"), std::string::npos) << dropped.err;
  EXPECT_EQ(json::parse(dropped.out).at("points"), 3);
  std::filesystem::remove_all(dir);
}

TEST(CliFit, GammaFromAStressStepTimeSeries) {
  // The model's own step response (σ₀ 0.3 → 0.4 at t = 1, φ = 0.78, L = 1) as a time series.
  const auto dir = temp_dir("fitgamma");
  rheochaos::fit::StepExperiment e;
  e.run.problem.phi = 0.78;
  e.run.problem.drive = rheochaos::base::Drive::constant(0.4);
  e.run.grid.length = 1.0;
  e.run.grid.points = 17;
  e.run.solver.rtol = 1e-10;
  e.run.solver.atol = 1e-13;
  e.sigma_before = 0.3;
  std::vector<double> t;
  for (int i = 1; i <= 30; ++i) t.push_back(0.01 * i);
  const auto gdot = rheochaos::fit::step_response(e, 0.03, t);
  {
    rheochaos::io::TimeSeriesWriter series(dir / "time_series.csv", {});
    for (std::size_t i = 0; i < t.size(); ++i) {
      rheochaos::io::TimeSeriesRow row;
      row.t = 1.0 + t[i];
      row.mean_gdot = gdot[i] * (1.0 + 1e-3 * std::sin(37.0 * static_cast<double>(i)));  // 0.1 % scatter
      series.write(row);
    }
  }
  const auto j = run_json("fit gamma " + (dir / "time_series.csv").string() +
                          " --phi 0.78 --sigma-before 0.3 --sigma 0.4 --t-step 1 --length 1 --points 17");
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_NEAR(j.at("gamma").get<double>(), 0.03, 4 * j.at("gamma_err").get<double>());
  EXPECT_LT(j.at("gamma_err").get<double>(), 0.003);
  EXPECT_EQ(j.at("t").size(), 30u);
  EXPECT_EQ(j.at("errors_given"), false);
  // The errors allow for serially correlated residuals (AR(1)) unless told otherwise.
  EXPECT_EQ(j.at("gamma_err_from"), "ar1");
  const auto independent = run_json("fit gamma " + (dir / "time_series.csv").string() +
                                    " --phi 0.78 --sigma-before 0.3 --sigma 0.4 --t-step 1 --length 1 --points 17 --errors independent");
  EXPECT_EQ(independent.at("gamma_err_from"), "independent");
  EXPECT_EQ(independent.at("gamma").get<double>(), j.at("gamma").get<double>());
  EXPECT_DOUBLE_EQ(independent.at("gamma_err").get<double>(), j.at("gamma_err_independent").get<double>());
  EXPECT_DOUBLE_EQ(j.at("gamma_err").get<double>(),
                   j.at("gamma_err_independent").get<double>() * std::sqrt(j.at("error_variance_ratio").get<double>()));
  const auto unknown_errors = rheochaos_run("fit gamma " + (dir / "time_series.csv").string() +
                                            " --phi 0.78 --sigma-before 0.3 --sigma 0.4 --t-step 1 --errors bootstrap");
  EXPECT_EQ(unknown_errors.exit_code, 2) << unknown_errors.err;
  EXPECT_NE(unknown_errors.err.find("'bootstrap'"), std::string::npos) << unknown_errors.err;
  // The same rows with a mean_gdot_err column (a mean over repeated runs): weighted by it.
  {
    rheochaos::io::TimeSeriesWriter series(dir / "mean.csv", {}, {"mean_gdot_err"});
    for (std::size_t i = 0; i < t.size(); ++i) {
      rheochaos::io::TimeSeriesRow row;
      row.t = 1.0 + t[i];
      row.mean_gdot = gdot[i] * (1.0 + 1e-3 * std::sin(37.0 * static_cast<double>(i)));
      const double error = 1e-3 * gdot[i];
      series.write(row, std::span<const double>(&error, 1));
    }
  }
  const auto w = run_json("fit gamma " + (dir / "mean.csv").string() +
                          " --phi 0.78 --sigma-before 0.3 --sigma 0.4 --t-step 1 --length 1 --points 17");
  EXPECT_EQ(w.at("errors_given"), true);
  EXPECT_EQ(w.at("gamma_at_bound"), false);
  EXPECT_NEAR(w.at("gamma").get<double>(), 0.03, 4 * w.at("gamma_err").get<double>());
  EXPECT_LT(w.at("chi2_dof").get<double>(), 2.0);  // scatter ~0.07 %, errors 0.1 %
  // A response without a visible transient (Γ = 1e-5) and --gamma-min 1e-3: an upper limit.
  {
    const auto fast = rheochaos::fit::step_response(e, 1e-5, t);
    rheochaos::io::TimeSeriesWriter series(dir / "fast.csv", {});
    for (std::size_t i = 0; i < t.size(); ++i) {
      rheochaos::io::TimeSeriesRow row;
      row.t = 1.0 + t[i];
      row.mean_gdot = fast[i];
      series.write(row);
    }
  }
  const auto floor = rheochaos_run("fit gamma " + (dir / "fast.csv").string() +
                                   " --phi 0.78 --sigma-before 0.3 --sigma 0.4 --t-step 1 --length 1 --points 17 --gamma-min 1e-3");
  EXPECT_EQ(floor.exit_code, 0) << floor.err;
  EXPECT_NE(floor.out.find("at its lower bound 0.001"), std::string::npos) << floor.out;
  EXPECT_NE(floor.err.find("upper limit"), std::string::npos) << floor.err;
  const auto bad = rheochaos_run("fit gamma " + (dir / "time_series.csv").string() + " --phi 0.81 --sigma-before 0.3 --sigma 0.4");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("no flowing state"), std::string::npos) << bad.err;
  std::filesystem::remove_all(dir);
}

TEST(CliFit, GammaFromTheStatisticsOfAStressControlledRun) {
  // The model's own periodic run (φ = 0.7975, σ₀ = 0.17, walls, L = 10, 32 nodes, Γ = 10⁻³,
  // perturbation seed 2) from t = 100 to 200 as a time series; the fit's runs use seed 1.
  const auto dir = temp_dir("fitgammastats");
  rheochaos::fit::StressRunExperiment e;
  e.run.problem.drive = rheochaos::base::Drive::constant(0.17);
  e.run.grid.points = 32;
  e.run.problem.initial.perturbation.seed = 2;
  e.transient = 100.0;
  const auto gdot = rheochaos::fit::stress_run_rate(e, 1e-3, 0.1, 1000);
  {
    rheochaos::io::TimeSeriesWriter series(dir / "time_series.csv", {});
    for (std::size_t i = 0; i < gdot.size(); ++i) {
      rheochaos::io::TimeSeriesRow row;
      row.t = 100.0 + 0.1 * static_cast<double>(i);
      row.mean_gdot = gdot[i];
      series.write(row);
    }
  }
  const std::string file = (dir / "time_series.csv").string();
  const std::string experiment = " --sigma 0.17 --length 10 --points 32 --transient 100";
  const auto j = run_json("fit gamma " + file + " --from statistics" + experiment +
                          " --gamma-min 5e-4 --gamma-max 2e-3 --scan-points 5");
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_NEAR(j.at("gamma").get<double>(), 1e-3, j.at("gamma_err").get<double>());
  EXPECT_LT(j.at("gamma_err").get<double>(), 1e-5);
  EXPECT_LT(j.at("chi2_dof").get<double>(), 3.0);
  EXPECT_EQ(j.at("statistics").size(), 3u);
  // The data's statistics in full, the compared ones equal to the table's.
  const auto& data = j.at("data_statistics");
  EXPECT_EQ(data.at("samples"), 1000);
  EXPECT_EQ(data.at("block_mean").size(), 8u);
  EXPECT_EQ(data.at("mean").get<double>(), j.at("statistics").at(0).at("data").get<double>());
  EXPECT_EQ(data.at("omega_peak").get<double>(), j.at("statistics").at(2).at("data").get<double>());
  EXPECT_EQ(j.at("gdot_model").size(), 1000u);
  EXPECT_EQ(j.at("profile_gamma").size(), j.at("profile_chi2").size());
  const auto centroid = run_json("fit gamma " + file + " --from statistics" + experiment +
                                 " --gamma-min 5e-4 --gamma-max 2e-3 --scan-points 5 --frequency centroid --omega-max 5");
  EXPECT_EQ(centroid.at("statistics").at(2).at("name"), "omega_centroid");
  EXPECT_EQ(centroid.at("omega_max").get<double>(), 5.0);
  EXPECT_TRUE(j.at("omega_max").is_null());  // no band: up to the Nyquist frequency
  EXPECT_NEAR(centroid.at("gamma").get<double>(), 1e-3, centroid.at("gamma_err").get<double>());
  const auto median = rheochaos_run("fit gamma " + file + " --from statistics" + experiment + " --frequency median");
  EXPECT_EQ(median.exit_code, 2) << median.err;
  EXPECT_NE(median.err.find("'median' is not one of none, peak, centroid"), std::string::npos) << median.err;
  const auto band = rheochaos_run("fit gamma " + file + " --from statistics" + experiment + " --omega-min 2 --omega-max 1");
  EXPECT_EQ(band.exit_code, 2) << band.err;
  EXPECT_NE(band.err.find("omega_max = 1 is not above omega_min = 2"), std::string::npos) << band.err;
  const auto unknown = rheochaos_run("fit gamma " + file + " --from spectra" + experiment);
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("--from 'spectra'"), std::string::npos) << unknown.err;
  const auto step = rheochaos_run("fit gamma " + file + experiment);  // --from step needs --sigma-before
  EXPECT_EQ(step.exit_code, 2) << step.err;
  EXPECT_NE(step.err.find("--sigma-before"), std::string::npos) << step.err;
  std::filesystem::remove_all(dir);
}

namespace {

const std::filesystem::path lammps_logs = std::filesystem::path(RHEOCHAOS_SOURCE_DIR) / "tests" / "data" / "lammps";

// The fields both fits must agree on, bit for bit (same numbers in, same fit).
void expect_same_fit(const json& a, const json& b, const std::vector<std::string>& keys) {
  for (const auto& k : keys) EXPECT_EQ(a.at(k), b.at(k)) << k;
}

}  // namespace

// LAMMPS logs of real lmp runs of exported decks (tests/data/lammps): `fit flowcurve LOG…` fits
// what `dem lammps-thermo` reports for each log (one point per rate), and `fit gamma LOG`
// (both fits) what it writes as time_series.csv.
TEST(CliFit, LammpsLogsFitAsTheThermoReadersOwnFiles) {
  const auto dir = temp_dir("fitlammps");
  std::string logs;
  std::ofstream csv(dir / "flowcurve.csv");
  csv << "# phi: 0.78\nrate,sigma_xy,sigma_err\n";
  csv.precision(17);
  for (const std::string rate : {"0.002", "0.005", "0.01", "0.02", "0.05"}) {
    const auto log = (lammps_logs / ("rate_" + rate + ".log")).string();
    logs += " " + log;
    const auto thermo = run_json("dem lammps-thermo " + log + " --transient 0.3 --blocks 10");
    csv << rate << ',' << thermo.at("sigma_xy").get<double>() << ',' << thermo.at("sigma_err").get<double>() << '\n';
  }
  csv.close();
  const auto from_logs = run_json("fit flowcurve" + logs);
  const auto from_csv = run_json("fit flowcurve " + (dir / "flowcurve.csv").string());
  expect_same_fit(from_logs, from_csv, {"phi", "a", "a_err", "b", "b_err", "c", "c_err", "chi2", "dof", "points", "converged"});
  EXPECT_EQ(from_logs.at("points"), 5);
  EXPECT_EQ(from_logs.at("sources").size(), 1u);  // one packing: one flow curve
  // --phi once per log: two packings, two sets
  const auto two = run_json("fit flowcurve" + logs + " --phi 0.78 --phi 0.78 --phi 0.78 --phi 0.79 --phi 0.79 --no-law");
  EXPECT_EQ(two.at("phi"), json({0.78, 0.79}));
  // logs and CSV files mix: the CSV file is a set of its own, after the logs' set
  const auto mixed = run_json("fit flowcurve" + logs + " " + (dir / "flowcurve.csv").string());
  EXPECT_EQ(mixed.at("sources").size(), 2u);
  EXPECT_EQ(mixed.at("sources")[1], (dir / "flowcurve.csv").string());
  const double a0 = mixed.at("a")[0].get<double>();
  EXPECT_NEAR(mixed.at("a")[1].get<double>(), a0, 1e-9 * a0);  // the same points twice

  const auto step = (lammps_logs / "stress_step.log").string();
  const auto thermo = rheochaos_run("dem lammps-thermo " + step + " --output " + (dir / "step").string());
  ASSERT_EQ(thermo.exit_code, 0) << thermo.err;
  const auto series = (dir / "step" / "time_series.csv").string();
  const std::string model = " --a 0.0065 --b 0.438 --c 146";  // DEM units (data/dem_fit's fit B at phi 0.80)
  const std::string step_fit = model + " --sigma-before 0.01 --sigma 0.02 --t-step 50 --bc top --length 8.17 --points 17";
  const auto gamma_log = run_json("fit gamma " + step + step_fit);
  const auto gamma_csv = run_json("fit gamma " + series + step_fit);
  expect_same_fit(gamma_log, gamma_csv, {"gamma", "gamma_err", "chi2", "points", "converged", "t", "gdot"});
  EXPECT_EQ(gamma_log.at("points"), 100);
  // statistics: the model is no 200-disk DEM (not converged, exit 1), but both inputs give the same
  const std::string stats = model + " --from statistics --sigma 0.02 --t-step 50 --bc plate --length 0.05 --plate-mass 10 "
                                    "--points 9 --transient 20 --scan-points 5 --gamma-min 1e-3 --json";
  const auto stats_log = rheochaos_run("fit gamma " + step + stats);
  const auto stats_csv = rheochaos_run("fit gamma " + series + stats);
  EXPECT_EQ(stats_log.exit_code, stats_csv.exit_code);
  expect_same_fit(json::parse(stats_log.out), json::parse(stats_csv.out), {"gamma", "chi2", "statistics", "t", "gdot", "gdot_model"});
  std::filesystem::remove_all(dir);
}

TEST(CliFit, TheWrongLammpsLogGetsOneLineAndExitTwo) {
  const auto dir = temp_dir("fitlammpsbad");
  const auto rate = (lammps_logs / "rate_0.01.log").string();
  const auto step = (lammps_logs / "stress_step.log").string();
  const auto head = [&](const std::string& name, int lines) {  // a log cut before its thermo table
    std::ifstream in(rate);
    std::ofstream out(dir / name);
    std::string line;
    for (int i = 0; i < lines && std::getline(in, line); ++i) out << line << '\n';
    return (dir / name).string();
  };
  const std::string gamma = " --sigma-before 0.01 --sigma 0.02";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"fit flowcurve " + step, "stress_step.log: a stress-controlled LAMMPS run"},
      {"fit gamma " + rate + gamma, "rate_0.01.log: a rate-controlled LAMMPS run"},
      {"fit gamma " + rate + " --from statistics --sigma 0.02", "rate-controlled"},
      {"fit flowcurve " + head("cut.log", 40), "cut.log: no LAMMPS thermo table found"},
      {"fit flowcurve " + rate + " --format csv", "rate_0.01.log:2: non-numeric entry"},
      {"fit gamma " + head("cut2.log", 40) + gamma, "cut2.log: no LAMMPS thermo table found"},
      {"fit flowcurve " + rate + " --format yaml", "--format 'yaml'"},
      {"fit flowcurve " + rate + " --transient 3", "no thermo row after the transient strain 3"},
      // the stress-step deck of the Gamma fit's experiment
      {"dem export-lammps --particles 100 --sigma 0.01 --sigma-final 0.02 --t-change 200 --t-end 100 --output " +
           (dir / "deck").string(), "t_change = 200 must be in (0, t_end = 100)"},
      {"dem export-lammps --particles 100 --sigma-final 0.02 --output " + (dir / "deck").string(), "--sigma-final needs --sigma"},
  };
  for (const auto& [args, mention] : cases) {
    const auto result = rheochaos_run(args);
    EXPECT_EQ(result.exit_code, 2) << args << "\n" << result.err;
    EXPECT_EQ(result.err_lines(), 1) << args << "\n" << result.err;
    EXPECT_NE(result.err.find(mention), std::string::npos) << args << "\n" << result.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "deck"));
  const auto deck = rheochaos_run("dem export-lammps --particles 100 --sigma 0.01 --sigma-final 0.03 --t-change 40 --output " +
                                  (dir / "deck").string());
  ASSERT_EQ(deck.exit_code, 0) << deck.err;
  EXPECT_NE(rheochaos::testing::slurp(dir / "deck" / "in.dem").find("variable sigma_imposed equal (time<40)*0.01+(time>=40)*0.029999999999999999"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

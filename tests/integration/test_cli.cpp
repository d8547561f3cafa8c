// The rheochaos CLI as a user meets it: JSON fields, files written, config files, and bad
// input answered with one line and exit code 2.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "rheochaos/stability/critical_points.hpp"
#include "rheochaos/stability/linear_stability.hpp"
#include "run_process.hpp"

using rheochaos::testing::run_shell;
using rheochaos::testing::temp_dir;
using nlohmann::json;

namespace {

const std::string cli = RHEOCHAOS_CLI_PATH;

rheochaos::testing::ProcessResult rheochaos_run(const std::string& args) { return run_shell(cli + " " + args); }

json run_json(const std::string& args) {
  const auto result = rheochaos_run(args + " --json");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return json::parse(result.out);
}

}  // namespace

TEST(Cli, PhaseDiagramJsonHasTheCharacteristicPackings) {
  const auto j = run_json("phase-diagram --phi-points 41");
  EXPECT_NEAR(j.at("phi_c").get<double>(), 0.795, 1e-9);
  EXPECT_NEAR(j.at("phi_sigma").get<double>(), 0.8003, 1e-9);
  EXPECT_NEAR(j.at("phi_eta").get<double>(), 0.819, 1e-9);
  EXPECT_NEAR(j.at("sigma_c").get<double>(), 1.0 / 6.0, 1e-15);
  EXPECT_EQ(j.at("boundaries").size(), 41u);
}

TEST(Cli, PhaseDiagramFollowsModelFlags) {
  const auto j = run_json("phase-diagram --phi-points 11 --b 0.5 --c 2 --phi-c 0.79 --phi-sigma 0.80 --phi-eta 0.83");
  EXPECT_NEAR(j.at("phi_c").get<double>(), 0.79, 1e-9);
  EXPECT_NEAR(j.at("phi_sigma").get<double>(), 0.80, 1e-9);
  EXPECT_NEAR(j.at("sigma_c").get<double>(), 0.5 / 12.0, 1e-15);
}

TEST(Cli, StabilityJsonMatchesTheLibrary) {
  const auto j = run_json("stability --phi 0.7975 --sigma 0.17 --gamma 0.001 --k 1.5");
  const rheochaos::model::ModelParameters p;
  const auto fc = p.flow_curve(0.7975);
  const auto rates = rheochaos::stability::flow_growth_rates(fc, 1e-3, 0.17, 1.5);
  ASSERT_EQ(j.at("omega").size(), 2u);
  EXPECT_NEAR(j["omega"][0][0].get<double>(), rates.hydrodynamic.real(), 1e-12);
  EXPECT_NEAR(j["omega"][0][1].get<double>(), rates.hydrodynamic.imag(), 1e-12);
  EXPECT_NEAR(j["omega"][1][0].get<double>(), rates.relaxational.real(), 1e-12);
  EXPECT_NEAR(j["omega"][1][1].get<double>(), rates.relaxational.imag(), 1e-12);
  EXPECT_NEAR(j.at("k_c").get<double>(), rheochaos::stability::critical_wavenumber(fc, 1e-3, 0.17), 1e-12);
  EXPECT_EQ(j.at("state"), "flow");
  EXPECT_EQ(j.at("regime"), "time-dependent");
}

TEST(Cli, StabilityPicksTheJammedStateWhereNoFlowExists) {
  const auto j = run_json("stability --phi 0.8035 --sigma 0.3 --k 1");
  EXPECT_EQ(j.at("state"), "jammed");
  EXPECT_EQ(j.at("flow_exists"), false);
  EXPECT_EQ(j.at("jammed_stable"), true);
  EXPECT_LT(j["omega"][0][0].get<double>(), 0);
  EXPECT_LT(j["omega"][1][0].get<double>(), 0);
}

TEST(Cli, FlowcurveJsonTableAndCsv) {
  const auto dir = temp_dir("flowcurve");
  const auto j = run_json("flowcurve --phi 0.8035 --points 50 --output " + dir.string());
  ASSERT_EQ(j.at("rows").size(), 50u);
  for (const auto& row : j["rows"]) {
    const double sigma = row["sigma"], gdot = row["gdot"];
    EXPECT_NEAR(gdot, j["a"].get<double>() * std::sqrt(sigma) - sigma + sigma * sigma, 1e-12);
  }
  EXPECT_FALSE(j.at("jammed_interval").is_null());
  const auto csv = rheochaos::testing::slurp(dir / "flowcurve.csv");
  EXPECT_NE(csv.find("sigma,gdot,gdot0,dgdot_dsigma,regime"), std::string::npos);
  EXPECT_NE(csv.find("# rheochaos_version"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Cli, PhaseDiagramWritesCsvAndFigure) {
  const auto dir = temp_dir("phase");
  const auto result = rheochaos_run("phase-diagram --phi-points 101 --output " + dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("phi_c"), std::string::npos);
  for (const char* file : {"phase_diagram.csv", "paths.csv", "summary.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / file)) << file;
  }
  // setup.sh installs Debian's python3-matplotlib, so the figure must be there.
  ASSERT_TRUE(std::filesystem::exists(dir / "phase_diagram.png")) << result.err;
  EXPECT_GT(std::filesystem::file_size(dir / "phase_diagram.png"), 20000u);
  std::filesystem::remove_all(dir);
}

TEST(Cli, ConfigFileSetsOptionsAndFlagsOverrideIt) {
  const auto dir = temp_dir("config");
  const auto config = dir / "run.toml";
  std::ofstream(config) << "# stability run\nphi = 0.7975\nsigma = 0.17\n\n[model]\ngamma = 0.01\n";
  auto j = run_json("stability --config " + config.string());
  EXPECT_DOUBLE_EQ(j.at("gamma").get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(j.at("sigma").get<double>(), 0.17);
  j = run_json("stability --config " + config.string() + " --gamma 0.002");
  EXPECT_DOUBLE_EQ(j.at("gamma").get<double>(), 0.002);
  std::filesystem::remove_all(dir);
}

TEST(Cli, HelpAndVersionSucceed) {
  for (const char* args : {"--help", "phase-diagram --help", "stability --help", "flowcurve --help", "--version"}) {
    const auto result = rheochaos_run(args);
    EXPECT_EQ(result.exit_code, 0) << args;
    EXPECT_FALSE(result.out.empty()) << args;
  }
}

struct BadInput {
  std::string args;
  std::string must_mention;
};

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, OneLineErrorNamingTheValueAndExitTwo) {
  const auto& [args, mention] = GetParam();
  const auto result = rheochaos_run(args);
  EXPECT_EQ(result.exit_code, 2) << args << "\n" << result.err;
  EXPECT_EQ(result.err_lines(), 1) << args << "\n" << result.err;
  EXPECT_NE(result.err.find(mention), std::string::npos) << args << "\n" << result.err;
  EXPECT_TRUE(result.out.empty()) << args << "\n" << result.out;
}

INSTANTIATE_TEST_SUITE_P(
    Values, CliBadInput,
    ::testing::Values(BadInput{"stability --phi abc --sigma 0.1", "abc"},
                      BadInput{"stability --phi nan --sigma 0.1", "nan"},
                      BadInput{"stability --sigma inf", "inf"},
                      BadInput{"stability --sigma -0.1", "sigma = -0.1"},
                      BadInput{"stability --sigma 0", "sigma = 0"},
                      BadInput{"stability --gamma 0", "Gamma = 0"},
                      BadInput{"stability --gamma -1e-3", "Gamma = -0.001"},
                      BadInput{"stability --k -2", "k = -2"},
                      BadInput{"stability --length -5", "L = -5"},
                      BadInput{"stability --length 0", "L = 0"},
                      BadInput{"stability --phi 1.5", "phi = 1.5"},
                      BadInput{"stability --phi -0.2", "phi = -0.2"},
                      BadInput{"stability --bc sideways", "sideways"},
                      BadInput{"stability --state molten", "molten"},
                      BadInput{"stability --state flow --phi 0.8035 --sigma 0.3", "no stationary flow"},
                      BadInput{"phase-diagram --phi-min 0.83 --phi-max 0.80", "phi range"},
                      BadInput{"phase-diagram --phi-points 1", "phi points = 1"},
                      BadInput{"phase-diagram --length -3", "L = -3"},
                      BadInput{"phase-diagram --c 0", "c = 0"},
                      BadInput{"phase-diagram --b -1", "b = -1"},
                      BadInput{"flowcurve --sigma-min -1", "sigma min = -1"},
                      BadInput{"flowcurve --points x7", "x7"},
                      BadInput{"flowcurve --law table", "--law-table"},
                      BadInput{"flowcurve --law table --law-table /nonexistent/a.csv", "/nonexistent/a.csv"},
                      BadInput{"flowcurve --a -0.2", "a = -0.2"},
                      BadInput{"flowcurve --law constant", "--a"},
                      BadInput{"flowcurve --a 0.3 --law table", "law table"},
                      BadInput{"flowcurve --a 0.3 --beta 2", "--beta"},
                      BadInput{"stability --bogus-flag 3", "--bogus-flag"},
                      BadInput{"teleport", "teleport"},
                      BadInput{"", "subcommand"}),
    [](const ::testing::TestParamInfo<BadInput>& case_info) {
      std::string name = std::to_string(case_info.index) + "_";
      for (char ch : case_info.param.args) name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(CliConfigErrors, MalformedAndMisspelledTomlKeys) {
  const auto dir = temp_dir("badtoml");
  const auto malformed = dir / "malformed.toml";
  std::ofstream(malformed) << "phi = 0.7975\nsigma = = 0.2\n";
  auto result = rheochaos_run("stability --config " + malformed.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err_lines(), 1) << result.err;
  EXPECT_NE(result.err.find("line 2"), std::string::npos) << result.err;

  const auto misspelled = dir / "misspelled.toml";
  std::ofstream(misspelled) << "phi = 0.7975\nsigmma = 0.2\n";
  result = rheochaos_run("stability --config " + misspelled.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_EQ(result.err_lines(), 1) << result.err;
  EXPECT_NE(result.err.find("sigmma"), std::string::npos) << result.err;

  const auto bad_value = dir / "bad_value.toml";
  std::ofstream(bad_value) << "phi = \"dense\"\n";
  result = rheochaos_run("stability --config " + bad_value.string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("dense"), std::string::npos) << result.err;

  result = rheochaos_run("stability --config " + (dir / "missing.toml").string());
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("missing.toml"), std::string::npos) << result.err;
  std::filesystem::remove_all(dir);
}

TEST(CliTableLaw, TabulatedLawFromFile) {
  const auto dir = temp_dir("table");
  const auto table = dir / "a_of_phi.csv";
  std::ofstream out(table);
  out << "# fitted a(phi)\nphi,a\n";
  const rheochaos::model::PowerLawPacking law = rheochaos::model::PowerLawPacking::paper_default();
  out.precision(17);
  constexpr double spacing = 0.0005;
  for (int i = 0; i <= 100; ++i) {
    const double phi = 0.78 + i * spacing;
    out << phi << "," << law.a(phi) << "\n";
  }
  out.close();
  const auto j = run_json("phase-diagram --phi-points 11 --phi-min 0.785 --phi-max 0.825 --law table --law-table " +
                          table.string());
  EXPECT_NEAR(j.at("phi_c").get<double>(), 0.795, 1e-5);
  EXPECT_NEAR(j.at("phi_sigma").get<double>(), 0.8003, 1e-5);
  EXPECT_NEAR(j.at("phi_eta").get<double>(), 0.819, spacing);  // kink of a(φ): table resolution
  std::filesystem::remove_all(dir);
}

TEST(CliConstantLaw, DashASetsAConstantLawInEveryModelCommandAndInToml) {
  auto j = run_json("flowcurve --phi 0.7 --a 0.3 --points 5");
  EXPECT_EQ(j.at("a").get<double>(), 0.3);
  j = run_json("flowcurve --phi 0.83 --law constant --a 0.3 --points 5");
  EXPECT_EQ(j.at("a").get<double>(), 0.3);
  j = run_json("stability --phi 0.81 --sigma 0.17 --a 0.3 --k 1");
  const auto fc = rheochaos::model::FlowCurve{0.3, 1.0, 1.0};
  EXPECT_NEAR(j.at("dgdot_dsigma").get<double>(), fc.strain_rate_slope(0.17), 1e-12);
  // A constant a below a_c = 0.5443 and above a_sigma = 0.3849: unstable at every phi, jammed at none.
  j = run_json("phase-diagram --phi-points 5 --a 0.45");
  EXPECT_TRUE(j.at("phi_c").is_null());
  EXPECT_TRUE(j.at("phi_eta").is_null());
  for (const auto& row : j.at("boundaries")) {
    EXPECT_EQ(row.at("a").get<double>(), 0.45);
    EXPECT_FALSE(row.at("unstable").is_null());
  }
  const auto dir = temp_dir("constant_law");
  const auto config = dir / "model.toml";
  std::ofstream(config) << "[model]\na = 0.3\nb = 1.0\nc = 1.0\n";
  j = run_json("flowcurve --phi 0.8 --points 5 --config " + config.string());
  EXPECT_EQ(j.at("a").get<double>(), 0.3);
  const auto result = rheochaos_run("integrate --config " + config.string() +
                                    " --phi 0.8 --sigma 1.5 --length 2 --points 16 --t-end 0.01 --perturbation none "
                                    "--json --output " + (dir / "run").string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NEAR(json::parse(result.out).at("mean_gdot").get<double>(), fc.strain_rate(1.5), 1e-9);
  std::filesystem::remove_all(dir);
}

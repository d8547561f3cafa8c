// rheochaos lyapunov: the JSON fields equal the library's result; bad input answered with one
// line naming the value and exit code 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "rheochaos/analysis/lyapunov.hpp"
#include "rheochaos/analysis/test_systems.hpp"
#include "run_process.hpp"

using nlohmann::json;
using rheochaos::testing::run_shell;

namespace {

const std::string cli = RHEOCHAOS_CLI_PATH;

TEST(CliLyapunov, LorenzJsonIsTheLibraryResult) {
  const auto result = run_shell(cli + " lyapunov --system lorenz --exponents 3 --transient 10 --t-max 100 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto j = json::parse(result.out);

  namespace analysis = rheochaos::analysis;
  analysis::LyapunovSettings s;
  s.exponents = 3;
  s.transient = 10;
  s.max_time = 100;
  s.integrator.rtol = 1e-6;  // the run flags' defaults
  s.integrator.atol = 1e-9;
  const auto lorenz = analysis::lorenz();
  const auto r = analysis::lyapunov_spectrum(lorenz.system, 0.0, lorenz.initial_state, s);
  ASSERT_EQ(j.at("lambda").size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(j.at("lambda")[i].get<double>(), r.lambda[i]);
    EXPECT_EQ(j.at("lambda_err")[i].get<double>(), r.lambda_err[i]);
  }
  EXPECT_EQ(j.at("kaplan_yorke").get<double>(), *r.kaplan_yorke);
  EXPECT_EQ(j.at("t_average").get<double>(), r.t_average);
  EXPECT_EQ(j.at("system"), "lorenz");
  EXPECT_NEAR(j.at("trace_average").get<double>(), -41.0 / 3.0, 1e-9);
}

TEST(CliLyapunov, ModelFixedPointHasANegativeExponent) {
  const auto result = run_shell(cli + " lyapunov --sigma 0.05 --points 11 --transient 20 --t-max 40 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto j = json::parse(result.out);
  EXPECT_LT(j.at("lambda")[0].get<double>(), 0.0);
  EXPECT_EQ(j.at("system"), "model");
  EXPECT_EQ(j.at("sigma").get<double>(), 0.05);
  EXPECT_EQ(j.at("points").get<int>(), 11);
}

TEST(CliLyapunov, BadInputIsOneLineAndExitCode2) {
  const std::pair<std::string, std::string> cases[] = {
      {"--system lorenz --exponents 4", "exponents = 4 must be between 1 and the size of system 'lorenz', 3"},
      {"--system lorenz96 --size 3", "lorenz96 size = 3"},
      {"--system lorenz --blocks 1", "blocks = 1"},
      {"--system lorenz --transient 0", "give a transient > 0 or a qr interval"},
      {"--system lorenz --t-max -1", "max time"},
      {"--points 11 --exponents 100", "exponents = 100 must be between 1 and the size of system 'model'"},
      {"--system henon", "--system"},
  };
  for (const auto& [args, message] : cases) {
    const auto result = run_shell(cli + " lyapunov " + args);
    EXPECT_EQ(result.exit_code, 2) << args;
    EXPECT_EQ(result.err_lines(), 1) << args << ": " << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos) << args << ": " << result.err;
  }
}

TEST(CliClassify, StationaryBelowTheWindowWithTheIssueFields) {
  const auto result = run_shell(cli + " classify --sigma 0.05 --points 11 --transient 20 --t-min 50 --t-max 50 --json");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto j = json::parse(result.out);
  EXPECT_EQ(j.at("class"), "stationary");
  EXPECT_TRUE(j.at("period").is_null());
  EXPECT_LT(j.at("lambda").get<double>(), 0.0);
  for (const char* key : {"omega_peak", "mean_gdot", "std_gdot", "lambda_err", "zero_one_K", "notes", "lyapunov"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GT(j.at("mean_gdot").get<double>(), 0.0);
  EXPECT_EQ(j.at("samples").get<int>(), 1000);
}

TEST(CliClassify, BadInputIsOneLineAndExitCode2) {
  const std::pair<std::string, std::string> cases[] = {
      {"--sample-interval -1", "sample interval"},
      {"--points 11 --blocks 1", "blocks = 1"},
      {"--sigma nan", "--sigma"},
  };
  for (const auto& [args, message] : cases) {
    const auto result = run_shell(cli + " classify " + args);
    EXPECT_EQ(result.exit_code, 2) << args;
    EXPECT_EQ(result.err_lines(), 1) << args << ": " << result.err;
    EXPECT_NE(result.err.find(message), std::string::npos) << args << ": " << result.err;
  }
}

}  // namespace

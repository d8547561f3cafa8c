// Every option of every command, fed what a user gets wrong: an empty string, no value, an
// empty list, and each wrong TOML type (string for a number, number for text, boolean, table,
// list for a single value). Each must end as one line "rheochaos: error: …" with exit code 2 and
// nothing on stdout — or, for a list documented to accept no values, be accepted. The commands
// and options are read from the CLI's own command tree, so a new command or option is covered
// without touching this file. run_cli runs in-process (as main() does) so that the ~2000 cases
// stay fast under the sanitizers; a few cases go through the binary at the end.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "run_process.hpp"

namespace {

using rheochaos::testing::slurp;
using rheochaos::testing::temp_dir;

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// run_cli(args) with stdout and stderr captured in files of `dir`.
Outcome run_in_process(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  const auto out_path = dir / "stdout", err_path = dir / "stderr";
  std::cout.flush();
  std::fflush(stdout);
  const int saved_out = dup(1), saved_err = dup(2);
  const int out_fd = open(out_path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
  const int err_fd = open(err_path.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0600);
  dup2(out_fd, 1);
  dup2(err_fd, 2);
  std::vector<std::string> storage{"rheochaos"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : storage) argv.push_back(a.data());
  Outcome r;
  try {
    r.exit_code = rheochaos::cli::run_cli(static_cast<int>(argv.size()), argv.data());
  } catch (const std::exception& e) {
    std::cerr << "EXCEPTION ESCAPED run_cli: " << e.what() << '\n';
    r.exit_code = -2;
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(stdout);
  std::fflush(stderr);
  dup2(saved_out, 1);
  dup2(saved_err, 2);
  for (int fd : {saved_out, saved_err, out_fd, err_fd}) close(fd);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

struct OptionInfo {
  std::string name;  // long name without dashes
  bool flag = false, list = false, may_be_empty = false, numeric = false;
};

struct CommandInfo {
  std::vector<std::string> path;        // e.g. {"dem", "shear"}
  std::vector<std::string> positionals;  // names of positional arguments (given an existing file)
  std::vector<OptionInfo> options;
};

std::vector<CommandInfo> command_tree() {
  CLI::App app;
  rheochaos::cli::Registry registry;
  rheochaos::cli::register_commands(app, registry);
  std::vector<CommandInfo> commands;
  for (const auto& command : registry) {
    CommandInfo info;
    for (const CLI::App* a = command.app; a->get_parent() != nullptr; a = a->get_parent()) {
      info.path.insert(info.path.begin(), a->get_name());
    }
    for (const CLI::Option* o : command.app->get_options()) {
      if (!o->nonpositional()) {
        info.positionals.push_back(o->get_name());
        continue;
      }
      if (o->get_lnames().empty() || o->get_lnames().front() == "help") continue;
      const std::string type = o->get_type_name();
      info.options.push_back({o->get_lnames().front(), o->get_expected_max() == 0, o->get_expected_max() > 1,
                              o->get_expected_min() == 0 && o->get_expected_max() > 1,
                              type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0});
    }
    commands.push_back(std::move(info));
  }
  return commands;
}

std::string label(const CommandInfo& c) {
  std::string s;
  for (const auto& p : c.path) s += (s.empty() ? "" : "_") + p;
  for (char& ch : s) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return s;
}

struct Case {
  std::vector<std::string> args;  // after the command path and positionals
  std::string toml;               // non-empty: written to a file given as --config
  bool may_be_accepted = false;   // a list documented to accept no values
  std::string what;
};

std::vector<Case> cases_for(const OptionInfo& o) {
  const std::string flag = "--" + o.name;
  std::string key = o.name;
  for (char& ch : key) ch = ch == '-' ? '_' : ch;
  std::vector<Case> cases;
  const auto toml = [&](const std::string& value, bool accepted = false) {
    cases.push_back({{}, key + " = " + value + "\n", accepted, "TOML " + key + " = " + value});
  };
  toml("{ x = 1 }");
  if (o.flag) {
    toml("\"yes\"");
    toml("1");
    toml("[]");
    toml("[true]");
    return cases;
  }
  cases.push_back({{flag, ""}, "", o.may_be_empty, flag + " ''"});
  cases.push_back({{flag}, "", o.may_be_empty, flag + " (no value)"});
  toml("\"\"");
  toml("[]", o.may_be_empty);
  toml("true");
  toml(o.numeric ? "\"text\"" : "1.5");
  if (o.numeric) {
    cases.push_back({{flag, "not-a-number"}, "", false, flag + " not-a-number"});
    toml("nan");
  }
  if (o.list) {
    toml(o.numeric ? "[1, \"a\"]" : "[1]");
  } else {
    toml(o.numeric ? "[1, 2]" : "[\"a\", \"b\"]");
  }
  return cases;
}

class EveryOption : public ::testing::TestWithParam<CommandInfo> {};

TEST_P(EveryOption, BadValuesEndAsOneLineErrorWithExitTwo) {
  const CommandInfo& command = GetParam();
  const auto dir = temp_dir("robust-" + label(command));
  const auto placeholder = dir / "placeholder.txt";
  std::ofstream(placeholder) << "not used\n";
  const auto config = dir / "case.toml";
  int checked = 0;
  for (const auto& option : command.options) {
    for (const auto& c : cases_for(option)) {
      std::vector<std::string> args = command.path;
      for (std::size_t i = 0; i < command.positionals.size(); ++i) args.push_back(placeholder.string());
      args.insert(args.end(), c.args.begin(), c.args.end());
      if (!c.toml.empty()) {
        std::ofstream(config) << c.toml;
        args.push_back("--config");
        args.push_back(config.string());
      }
      const auto r = run_in_process(args, dir);
      const std::string context = label(command) + ": " + c.what + "\nstderr: " + r.err + "stdout: " + r.out;
      ++checked;
      if (c.may_be_accepted && r.exit_code == 0) continue;
      EXPECT_EQ(r.exit_code, 2) << context;
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << context;
      EXPECT_EQ(r.err.rfind("rheochaos: error: ", 0), 0u) << context;
      EXPECT_TRUE(r.out.empty()) << context;
    }
  }
  EXPECT_GT(checked, 0) << "no options found";
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Commands, EveryOption, ::testing::ValuesIn(command_tree()),
                         [](const ::testing::TestParamInfo<CommandInfo>& p) { return label(p.param); });

// run_cli adds only the command named on the command line: each name must add exactly that
// command (a wrong pairing in the table would run another command's options under the name).
TEST(CliRegistration, EachTopLevelNameAddsExactlyItsCommand) {
  for (const auto& command : rheochaos::cli::top_level_commands()) {
    CLI::App app;
    rheochaos::cli::Registry registry;
    command.add(app, registry);
    const auto subs = app.get_subcommands([](const CLI::App*) { return true; });
    ASSERT_EQ(subs.size(), 1u) << command.name;
    EXPECT_EQ(subs.front()->get_name(), command.name);
    EXPECT_FALSE(registry.empty()) << command.name;
  }
  CLI::App all;
  rheochaos::cli::Registry registry;
  rheochaos::cli::register_commands(all, registry);
  EXPECT_EQ(all.get_subcommands([](const CLI::App*) { return true; }).size(),
            rheochaos::cli::top_level_commands().size());
}

TEST(CliRegistration, AnUnknownCommandIsOneLineNamingIt) {
  const auto dir = temp_dir("robust-unknown");
  const auto r = run_in_process({"flowcurv", "--phi", "0.8"}, dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rheochaos: error: unknown command 'flowcurv' (see rheochaos --help)\n");
  EXPECT_TRUE(r.out.empty());
  std::filesystem::remove_all(dir);
}

TEST(CliRegistration, HelpListsEveryCommand) {
  const auto dir = temp_dir("robust-help");
  const auto r = run_in_process({"--help"}, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const auto& command : rheochaos::cli::top_level_commands()) {
    EXPECT_NE(r.out.find(std::string("  ") + command.name), std::string::npos) << command.name << "\n" << r.out;
  }
  std::filesystem::remove_all(dir);
}

// The cases of the issue through the real binary: exit code and stderr as a user sees them.
TEST(CliRobustness, EmptyLengthListMeansNoFiniteSizesInTomlAndOnTheCommandLine) {
  const auto dir = temp_dir("robust-length");
  std::ofstream(dir / "empty.toml") << "length = []\n";
  const std::string cli = RHEOCHAOS_CLI_PATH;
  const std::string fast = " phase-diagram --phi-points 5 --path-points 3 --json";
  for (const std::string& args : {fast + " --config " + (dir / "empty.toml").string(), fast + " --length"}) {
    const auto r = rheochaos::testing::run_shell(cli + args);
    ASSERT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["lengths"], nlohmann::json::array()) << args;
  }
  const auto two = rheochaos::testing::run_shell(cli + fast + " --length 3 --length 4");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(nlohmann::json::parse(two.out)["lengths"], nlohmann::json::parse("[3.0, 4.0]"));
  const auto empty = rheochaos::testing::run_shell(cli + " stability --phi ''");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_EQ(empty.err, "rheochaos: error: --phi: empty value\n");
  std::filesystem::remove_all(dir);
}

}  // namespace

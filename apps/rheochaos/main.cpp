// rheochaos — command-line front end of the library. Thin by design: parse options, call the
// library, print or write results. Exit codes: 0 ok, 1 computation failed, 2 bad input.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "rheochaos/version.hpp"

namespace {

int depth(const CLI::App* app) {
  int d = 0;
  for (; app->get_parent() != nullptr; app = app->get_parent()) ++d;
  return d;
}

std::string one_line(std::string message) {
  for (char& ch : message) {
    if (ch == '\n') ch = ' ';
  }
  while (!message.empty() && message.back() == ' ') message.pop_back();
  // CLI11 calls every config file "INI"; ours are TOML.
  const std::string ini = "INI was not able to parse ";
  if (message.rfind(ini, 0) == 0) message = "unknown config key '" + message.substr(ini.size()) + "'";
  return message;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rheochaos::cli;
  CLI::App app{"rheochaos: hydrodynamic model of frictional granular flow (Grob, Zippelius, "
               "Heussinger, 'Rheological chaos of frictional grains')",
               "rheochaos"};
  app.config_formatter(std::make_shared<TomlConfig>());
  app.set_version_flag("--version", std::string(rheochaos::build_info::version) + " (" +
                                        rheochaos::build_info::git_describe + ")");
  app.require_subcommand(1);
  app.fallthrough(false);

  Registry registry;
  register_flowcurve(app, registry);
  register_stability(app, registry);
  register_phase_diagram(app, registry);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rheochaos: error: " << one_line(e.what()) << '\n';
    return exit_bad_input;
  }

  const Command* selected = nullptr;
  for (const auto& command : registry) {
    if (command.app->parsed() && (!selected || depth(command.app) > depth(selected->app))) {
      selected = &command;
    }
  }
  if (!selected) {
    std::cerr << "rheochaos: error: no command given (see rheochaos --help)\n";
    return exit_bad_input;
  }
  try {
    return selected->run();
  } catch (const std::invalid_argument& e) {
    std::cerr << "rheochaos: error: " << one_line(e.what()) << '\n';
    return exit_bad_input;
  } catch (const std::domain_error& e) {
    std::cerr << "rheochaos: error: " << one_line(e.what()) << '\n';
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "rheochaos: error: " << one_line(e.what()) << '\n';
    return exit_failure;
  }
}

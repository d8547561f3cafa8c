// rheochaos — command-line front end of the library. Thin by design: parse options, call the
// library, print or write results. Exit codes: 0 ok, 1 computation failed, 2 bad input.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include "commands.hpp"
#include "rheochaos/options/option_file.hpp"
#include "rheochaos/version.hpp"

namespace rheochaos::cli {
namespace {

int depth(const CLI::App* app) {
  int d = 0;
  for (; app->get_parent() != nullptr; app = app->get_parent()) ++d;
  return d;
}

int error(std::string message, int code) {
  for (char& ch : message) ch = ch == '\n' ? ' ' : ch;
  while (!message.empty() && message.back() == ' ') message.pop_back();
  std::cerr << "rheochaos: error: " << message << '\n';
  return code;
}

}  // namespace

const std::vector<TopLevelCommand>& top_level_commands() {
  static const std::vector<TopLevelCommand> commands{
      {"flowcurve", register_flowcurve}, {"stability", register_stability}, {"phase-diagram", register_phase_diagram},
      {"dem", register_dem},             {"integrate", register_integrate}, {"spectrum", register_spectrum},
      {"lyapunov", register_lyapunov},   {"classify", register_classify},   {"fit", register_fit},
      {"sweep", register_sweep}};
  return commands;
}

void register_commands(CLI::App& app, Registry& registry) {
  for (const auto& command : top_level_commands()) command.add(app, registry);
}

int run_cli(int argc, char** argv) {
  CLI::App app{"rheochaos: hydrodynamic model of frictional granular flow (Grob, Zippelius, "
               "Heussinger, 'Rheological chaos of frictional grains')",
               "rheochaos"};
  app.set_version_flag("--version", std::string(build_info::version) + " (" + build_info::git_describe + ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  Registry registry;
  if (argc > 1 && argv[1][0] != '-') {
    const auto& commands = top_level_commands();
    const auto named = std::find_if(commands.begin(), commands.end(),
                                    [&](const TopLevelCommand& c) { return c.name == std::string_view(argv[1]); });
    if (named == commands.end()) {
      return error("unknown command '" + std::string(argv[1]) + "' (see rheochaos --help)", exit_bad_input);
    }
    named->add(app, registry);
  } else {
    register_commands(app, registry);
  }
  const Command* selected = nullptr;
  try {
    app.parse(argc, argv);
    for (const auto& command : registry) {
      if (command.app->parsed() && (!selected || depth(command.app) > depth(selected->app))) selected = &command;
    }
    // The config file last: a key sets its option only if the command line did not.
    const options::Option* config = selected ? selected->table->find("config") : nullptr;
    if (config && config->given) options::apply_config_file(*selected->table, config->given_values.front());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const std::exception& e) {  // CLI::ParseError and anything a validator throws
    return error(e.what(), exit_bad_input);
  }
  if (!selected) return error("no command given (see rheochaos --help)", exit_bad_input);
  try {
    return selected->run();
  } catch (const std::invalid_argument& e) {
    return error(e.what(), exit_bad_input);
  } catch (const std::domain_error& e) {
    return error(e.what(), exit_bad_input);
  } catch (const std::exception& e) {
    return error(e.what(), exit_failure);
  } catch (...) {
    return error("unknown failure", exit_failure);
  }
}

}  // namespace rheochaos::cli

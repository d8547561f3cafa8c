#pragma once
// Each subcommand lives in its own command_<name>.cpp and registers itself here.
#include "cli_support.hpp"

namespace rheochaos::cli {

void register_flowcurve(CLI::App& app, Registry& registry);
void register_stability(CLI::App& app, Registry& registry);
void register_phase_diagram(CLI::App& app, Registry& registry);
void register_dem(CLI::App& app, Registry& registry);
void register_integrate(CLI::App& app, Registry& registry);
void register_spectrum(CLI::App& app, Registry& registry);
void register_lyapunov(CLI::App& app, Registry& registry);
void register_classify(CLI::App& app, Registry& registry);
void register_fit(CLI::App& app, Registry& registry);
void register_sweep(CLI::App& app, Registry& registry);

}  // namespace rheochaos::cli

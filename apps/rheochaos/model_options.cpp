#include "model_options.hpp"

#include <stdexcept>

#include "cli_support.hpp"
#include "rheochaos/io/numeric_table.hpp"

namespace rheochaos::cli {
namespace {

std::vector<std::string> relaxation_names() {
  std::vector<std::string> names;
  for (auto r : model::all_relaxation_rates) names.emplace_back(model::to_string(r));
  return names;
}

}  // namespace

void add_model_options(CLI::App& app, ModelOptions& o, bool with_gamma) {
  const std::string group = "Model";
  app.add_option("--b", o.spec.b, "Frictional coefficient b of the flow curve (>= 0)")
      ->check(Finite)->capture_default_str()->group(group);
  app.add_option("--c", o.spec.c, "Plastic coefficient c of the flow curve (> 0)")
      ->check(Finite)->capture_default_str()->group(group);
  if (with_gamma) {
    app.add_option("--gamma", o.spec.Gamma, "Relaxation constant Gamma, tau = Gamma/gdot (> 0)")
        ->check(Finite)->capture_default_str()->group(group);
  }
  app.add_option("--law", o.spec.law, "a(phi) law: power | table | constant (default: power, or constant with --a)")
      ->check(CLI::IsMember({"power", "table", "constant"}))->group(group);
  app.add_option("--a", o.spec.a, "Constant law: a(phi) = A at every phi (>= 0)")->check(Finite)->group(group);
  app.add_option("--a-c", o.spec.a_c, "Power law: a at phi_c (default: the critical a of b, c)")
      ->check(Finite)->group(group);
  app.add_option("--phi-c", o.spec.phi_c, "Power law: phi_c")->check(Finite)->capture_default_str()->group(group);
  app.add_option("--phi-sigma", o.spec.phi_sigma, "Power law: phi_sigma, fixes the exponent")
      ->check(Finite)->capture_default_str()->group(group);
  app.add_option("--phi-eta", o.spec.phi_eta, "Power law: phi_eta, where a = 0")
      ->check(Finite)->capture_default_str()->group(group);
  app.add_option("--beta", o.spec.beta, "Power law exponent (overrides --phi-sigma)")->check(Finite)->group(group);
  app.add_option("--law-table", o.law_table, "Table law: file of (phi, a) rows")->group(group);
  app.add_option("--negative-stress", o.spec.negative_stress, "Continuation to sigma < 0: odd | reject")
      ->check(CLI::IsMember({"odd", "reject"}))->capture_default_str()->group(group);
  app.add_option("--relaxation", o.spec.relaxation,
                 "Relaxation rate of w: literal (gdot/Gamma) | absolute (|gdot|/Gamma) | positive (max(gdot,0)/Gamma) | "
                 "braked (literal, but |gdot|/Gamma where gdot < 0 and w > b sigma: backward flow is always braked)")
      ->check(CLI::IsMember(relaxation_names()))->capture_default_str()->group(group);
}

model::ModelParameters ModelOptions::build() const {
  if (law_table.empty()) return spec.build();
  if (spec.law != "table") throw std::invalid_argument("--law-table needs --law table");
  io::NumericTable table;
  try {
    table = io::read_numeric_table(law_table);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // an unreadable input file is bad input
  }
  if (table.columns.size() < 2) {
    throw std::invalid_argument("a(phi) table '" + law_table + "' needs two columns (phi, a)");
  }
  auto with_table = spec;
  with_table.table_phi = table.columns[0];
  with_table.table_a = table.columns[1];
  return with_table.build();
}

}  // namespace rheochaos::cli

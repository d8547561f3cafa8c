#include "rheochaos/options/model_options.hpp"

#include <stdexcept>

#include "rheochaos/io/numeric_table.hpp"

namespace rheochaos::options {

void add_model_options(OptionTable& t, ModelRequest& r, bool with_gamma) {
  auto& s = r.spec;
  std::vector<std::string> relaxations;
  for (auto rate : model::all_relaxation_rates) relaxations.emplace_back(model::to_string(rate));
  t.group("Model");
  t.number("b", s.b, "Frictional coefficient b of the flow curve (>= 0)");
  t.number("c", s.c, "Plastic coefficient c of the flow curve (> 0)");
  if (with_gamma) t.number("gamma", s.Gamma, "Relaxation constant Gamma, tau = Gamma/gdot (> 0)");
  t.text("law", s.law, "a(phi) law: power | table | constant (default: power, or constant with --a)",
         {"power", "table", "constant"});
  t.number("a", s.a, "Constant law: a(phi) = A at every phi (>= 0)");
  t.number("a-c", s.a_c, "Power law: a at phi_c (0: the critical a of b, c)");
  t.number("phi-c", s.phi_c, "Power law: phi_c");
  t.number("phi-sigma", s.phi_sigma, "Power law: phi_sigma, fixes the exponent");
  t.number("phi-eta", s.phi_eta, "Power law: phi_eta, where a = 0");
  t.number("beta", s.beta, "Power law exponent (0: from --phi-sigma)");
  t.text("law-table", r.law_table, "Table law: file of (phi, a) rows");
  t.text("negative-stress", s.negative_stress, "Continuation to sigma < 0: odd | reject", {"odd", "reject"});
  t.text("relaxation", s.relaxation,
         "Relaxation rate of w: literal (gdot/Gamma) | absolute (|gdot|/Gamma) | positive (max(gdot,0)/Gamma) | "
         "braked (literal, but |gdot|/Gamma where gdot < 0 and w > b sigma: backward flow is always braked)",
         relaxations);
  t.number("brake-width", s.brake_width,
           "braked: round its corners over this width in gdot and w - b sigma (default 1e-4; 0: sharp, whose "
           "kinks make Lyapunov exponents costly and biased)");
}

model::ModelParameters ModelRequest::build() const {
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

}  // namespace rheochaos::options

#include "rheochaos/model/model_spec.hpp"

#include <memory>
#include <stdexcept>

#include "rheochaos/model/critical_coefficients.hpp"
#include "rheochaos/model/packing_law.hpp"
#include "rheochaos/base/validation.hpp"

namespace rheochaos::model {

NegativeStress parse_negative_stress(std::string_view name) {
  if (name == "odd") return NegativeStress::odd_extension;
  if (name == "reject") return NegativeStress::reject;
  throw std::invalid_argument("negative stress '" + std::string(name) + "' is not odd | reject");
}

RelaxationRate parse_relaxation_rate(std::string_view name) {
  for (auto r : all_relaxation_rates) {
    if (name == to_string(r)) return r;
  }
  throw std::invalid_argument("relaxation '" + std::string(name) + "' is not literal | absolute | positive | braked");
}

ModelParameters ModelSpec::build() const {
  ModelParameters p;
  p.b = b;
  p.c = c;
  p.Gamma = Gamma;
  p.negative_stress = parse_negative_stress(negative_stress);
  p.relaxation_rate = parse_relaxation_rate(relaxation);
  if (brake_width) {
    validate_brake_width(p.relaxation_rate, *brake_width);
    p.brake_width = *brake_width;
  } else if (p.relaxation_rate != RelaxationRate::braked) {
    p.brake_width = 0.0;
  }
  FlowCurve{0.0, b, c}.validate();
  const std::string kind = law.empty() ? (a ? "constant" : "power") : law;
  if (a && kind != "constant") {
    throw std::invalid_argument("a = " + base::format_value(*a) + " sets a constant law; it cannot be combined with law " + kind);
  }
  if (kind == "constant") {
    if (!a) throw std::invalid_argument("law constant needs a value of a (--a A)");
    if (!table_phi.empty() || a_c != 0.0 || beta != 0.0) {
      throw std::invalid_argument("a constant law (--a) cannot be combined with a table (--law-table), a_c (--a-c) or beta (--beta)");
    }
    p.packing_law = std::make_shared<ConstantPacking>(*a);
  } else if (kind == "table") {
    if (table_phi.empty()) throw std::invalid_argument("law table needs (phi, a) rows (--law-table FILE)");
    if (table_phi.size() != table_a.size()) {
      throw std::invalid_argument("a(phi) table has " + std::to_string(table_phi.size()) + " phi and " +
                                  std::to_string(table_a.size()) + " a values");
    }
    p.packing_law = std::make_shared<TabulatedPacking>(table_phi, table_a);
  } else if (kind == "power") {
    if (!table_phi.empty()) throw std::invalid_argument("(phi, a) rows (--law-table) need law table");
    const double amplitude = a_c != 0.0 ? a_c : critical_a(b, c);
    const double exponent = beta != 0.0 ? beta : PowerLawPacking::exponent_for_yield_point(phi_c, phi_sigma, phi_eta);
    p.packing_law = std::make_shared<PowerLawPacking>(amplitude, phi_c, phi_eta, exponent);
  } else {
    throw std::invalid_argument("law '" + law + "' is not power | table | constant");
  }
  p.validate();
  return p;
}

}  // namespace rheochaos::model

#pragma once
// The model as a user states it — the CLI's model flags, a TOML [model] table or Python keyword
// arguments — and the one place that turns it into validated ModelParameters. Every front end
// fills a ModelSpec and calls build(), so the rules (default a_c, β from φ_σ, which law needs
// which field) exist once.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rheochaos/model/model_parameters.hpp"

namespace rheochaos::model {

struct ModelSpec {
  double b = 1.0;
  double c = 1.0;
  double Gamma = 1e-3;
  std::string law;            // power | table | constant; empty: constant if `a` is given, else power
  std::optional<double> a;    // constant: a(φ) = a at every φ (the CLI's --a)
  double a_c = 0.0;           // power: a at φ_c; 0 means the critical a of (b, c), so φ_c is the critical point
  double phi_c = 0.795;
  double phi_sigma = 0.8003;  // power: sets β unless beta is given
  double phi_eta = 0.819;
  double beta = 0.0;          // power: exponent; 0 means derived from φ_σ
  std::vector<double> table_phi, table_a;  // table: the (φ, a) rows
  std::string negative_stress = "odd";     // odd | reject
  std::string relaxation = "braked";       // literal | absolute | positive | braked
  // braked: rounded corners of this width (0: sharp); unset: default_brake_width for braked.
  // A width > 0 given with another rate is an error (it would be ignored).
  std::optional<double> brake_width;

  // Validated parameters; throws std::invalid_argument naming the offending value or field.
  [[nodiscard]] ModelParameters build() const;
};

// "odd" | "reject"; "literal" | "absolute" | "positive" | "braked". Throw std::invalid_argument naming the text.
[[nodiscard]] NegativeStress parse_negative_stress(std::string_view name);
[[nodiscard]] RelaxationRate parse_relaxation_rate(std::string_view name);

}  // namespace rheochaos::model

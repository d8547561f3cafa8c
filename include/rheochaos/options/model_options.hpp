#pragma once
// The options that define the σ–w model: b, c, Γ and the a(φ) law (every model command's).
#include <string>

#include "rheochaos/model/model_spec.hpp"
#include "rheochaos/options/option_table.hpp"

namespace rheochaos::options {

// A model as asked for by name; law_table names the file its (phi, a) rows come from.
struct ModelRequest {
  model::ModelSpec spec;
  std::string law_table;

  // Reads the table file if any and builds the parameters; throws std::invalid_argument.
  [[nodiscard]] model::ModelParameters build() const;
};

// Group "Model". `with_gamma` is false where Γ plays no role (the flow curve).
void add_model_options(OptionTable& table, ModelRequest& request, bool with_gamma = true);

}  // namespace rheochaos::options

#pragma once
// The model options for a command that declares its other options with CLI11 itself (fit gamma).
#include <memory>

#include "cli_support.hpp"
#include "rheochaos/options/model_options.hpp"

namespace rheochaos::cli {

struct ModelOptions : options::ModelRequest {
  std::shared_ptr<options::OptionTable> table = std::make_shared<options::OptionTable>();
};

inline void add_model_options(CLI::App& app, ModelOptions& o, bool with_gamma = true) {
  options::add_model_options(*o.table, o, with_gamma);
  add_options(app, *o.table);
}

}  // namespace rheochaos::cli

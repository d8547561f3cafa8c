#include "rheochaos/options/common_options.hpp"

namespace rheochaos::options {

void add_common_options(OptionTable& t, CommonRequest& r) {
  t.group("Options");
  t.text("config", r.config_file, "TOML file of option values (keys are the long flag names; flags override it)");
  t.flag("json", r.json, "Print a machine-readable JSON object instead of text");
  t.text("output", r.output_dir, "Write result files (CSV, PNG) into this directory");
}

}  // namespace rheochaos::options

#pragma once
// --config FILE, --json and --output DIR: every command has them.
#include <string>

#include "rheochaos/options/option_table.hpp"

namespace rheochaos::options {

struct CommonRequest {
  std::string config_file;  // read by options::apply_config_file after the command line
  bool json = false;
  std::string output_dir;
};

void add_common_options(OptionTable& table, CommonRequest& request);

}  // namespace rheochaos::options

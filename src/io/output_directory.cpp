#include "rheochaos/io/output_directory.hpp"

#include <stdexcept>
#include <system_error>

namespace rheochaos::io {

std::filesystem::path create_output_directory(const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error("cannot create output directory '" + dir.string() + "'");
  }
  return dir;
}

}  // namespace rheochaos::io

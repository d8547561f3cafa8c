#pragma once
// The directory a command or run writes its files into.
#include <filesystem>

namespace rheochaos::io {

// Creates `dir` (and its parents) if needed and returns it; throws std::runtime_error naming it
// if that is impossible or it is not a directory.
std::filesystem::path create_output_directory(const std::filesystem::path& dir);

}  // namespace rheochaos::io

#pragma once
// A DEM RunState in checkpoint.h5: io::save_checkpoint's file (atomic replace, parameter
// fingerprint) with the named arrays of dem::to_checkpoint_record under /arrays, its texts and
// the protocol under /run, /state empty and t = the simulation time (notes/io-formats.md).
#include <filesystem>

#include "rheochaos/dem/run_state.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/csv_writer.hpp"

namespace rheochaos::recording {

// Throws std::runtime_error naming the path if the file cannot be written.
void save_dem_checkpoint(const std::filesystem::path& path, const dem::RunState& state, const io::Metadata& parameters);

// The state to resume a run with `parameters` from. Throws std::invalid_argument with a
// one-line message starting "cannot resume" if the file is missing, unreadable or damaged, has
// another layout (naming the positional layout of rheochaos 0.1, which is not read) or is from
// a different run (naming the first parameter that differs).
[[nodiscard]] dem::RunState load_dem_checkpoint(const std::filesystem::path& path, const io::Metadata& parameters);
// The state of a loaded checkpoint (io::RunDirectory loads and checks the parameters);
// std::invalid_argument "cannot resume from 'path': …" for another layout.
[[nodiscard]] dem::RunState dem_state(const io::Checkpoint& checkpoint, const std::filesystem::path& path);

}  // namespace rheochaos::recording

#pragma once
// Checkpoints of a run: the time, the integrator's raw unknowns (plus any further named
// arrays), the parameter set that identifies the run and its fingerprint, and run counters
// (solver statistics, output rows, next output index). Format: one small HDF5 file, see
// notes/io-formats.md. Saving is an atomic replace — write "<name>.tmp-<pid>" in the same
// directory, flush, fsync, rename over the old file, fsync the directory — so a kill at any
// moment leaves either the previous or the new checkpoint, never a torn one.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "rheochaos/io/attributes.hpp"
#include "rheochaos/io/csv_writer.hpp"

namespace rheochaos::io {

struct Checkpoint {
  double t = 0.0;
  std::vector<double> state;  // the integrator's unknowns at t
  std::vector<std::pair<std::string, std::vector<double>>> arrays;  // e.g. {"state_derivative", y'}
  // The parameters that determine the trajectory, as canonical (name, text) pairs; their
  // fingerprint is stored with them and checked on load.
  Metadata parameters;
  Attributes run;  // counters and free-form metadata (steps, rhs_evals, next_output, ...)

  [[nodiscard]] const std::vector<double>* array(const std::string& name) const;
};

// FNV-1a 64-bit hash of the parameters sorted by name, as 16 hex digits. Order-independent.
[[nodiscard]] std::string parameter_fingerprint(const Metadata& parameters);

// Atomically writes `checkpoint` to `path`; throws std::runtime_error naming the path on
// failure (the previous checkpoint, if any, is then untouched).
void save_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

// Throws std::runtime_error naming the file if it is missing, unreadable or not a checkpoint,
// or if its stored fingerprint does not match its stored parameters (a damaged file).
[[nodiscard]] Checkpoint load_checkpoint(const std::filesystem::path& path);

// Throws std::invalid_argument with a one-line message naming the first parameter (in name
// order) whose value differs, or that only one side has, e.g.
//   "checkpoint 'out/checkpoint.h5' is from a different run: sigma = 0.1 there, 0.12 here".
void require_same_parameters(const Checkpoint& checkpoint, const Metadata& expected,
                             const std::filesystem::path& path);

}  // namespace rheochaos::io

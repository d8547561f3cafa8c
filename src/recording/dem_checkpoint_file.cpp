#include "rheochaos/recording/dem_checkpoint_file.hpp"

#include <stdexcept>
#include <string>

#include "rheochaos/dem/checkpoint_layout.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/io/numeric_attributes.hpp"

namespace rheochaos::recording {

void save_dem_checkpoint(const std::filesystem::path& path, const dem::RunState& state, const io::Metadata& parameters) {
  dem::CheckpointRecord record = dem::to_checkpoint_record(state);
  io::Checkpoint c;
  c.t = state.simulation.time;
  c.arrays = std::move(record.arrays);
  for (auto& attribute : io::numeric_attributes(record.texts)) c.run.push_back(std::move(attribute));
  c.run.push_back({"steps", static_cast<std::int64_t>(state.simulation.steps)});
  c.parameters = parameters;
  io::save_checkpoint(path, c);
}

dem::RunState dem_state(const io::Checkpoint& c, const std::filesystem::path& path) {
  dem::CheckpointRecord record;
  record.arrays = c.arrays;
  for (const auto& attribute : c.run) record.texts.emplace_back(attribute.name, io::to_text(attribute.value));
  try {
    return dem::from_checkpoint_record(record);
  } catch (const dem::CheckpointLayoutError& e) {
    throw std::invalid_argument("cannot resume from '" + path.string() + "': " + e.what());
  }
}

dem::RunState load_dem_checkpoint(const std::filesystem::path& path, const io::Metadata& parameters) {
  io::Checkpoint c;
  try {
    c = io::load_checkpoint(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string("cannot resume: ") + e.what());
  }
  dem::RunState state = dem_state(c, path);
  io::require_same_parameters(c, parameters, path);
  return state;
}

}  // namespace rheochaos::recording

#include "rheochaos/io/run_directory.hpp"

#include <map>

#include "rheochaos/io/output_directory.hpp"

namespace rheochaos::io {

std::vector<std::string> parameter_differences(const Metadata& there_list, const Metadata& here_list) {
  const std::map<std::string, std::string> there(there_list.begin(), there_list.end());
  const std::map<std::string, std::string> here(here_list.begin(), here_list.end());
  std::vector<std::string> out;
  auto a = there.begin();
  auto b = here.begin();
  while (a != there.end() || b != here.end()) {
    if (b == here.end() || (a != there.end() && a->first < b->first)) {
      out.push_back(a->first + " = " + a->second + " there, none here");
      ++a;
    } else if (a == there.end() || b->first < a->first) {
      out.push_back(b->first + ": none there, " + b->second + " here");
      ++b;
    } else {
      if (a->second != b->second) out.push_back(a->first + " = " + a->second + " there, " + b->second + " here");
      ++a;
      ++b;
    }
  }
  return out;
}

RunDirectory::RunDirectory(std::filesystem::path directory, StartMode mode, Metadata parameters,
                           std::vector<std::string> run_files, const std::vector<std::string>& required_on_resume,
                           const std::function<void(const Checkpoint&)>& check_layout)
    : directory_(std::move(directory)), mode_(mode), parameters_(std::move(parameters)), run_files_(std::move(run_files)) {
  namespace fs = std::filesystem;
  if (!enabled()) {
    if (mode_ == StartMode::resume) throw std::invalid_argument("resume needs an output directory");
    return;
  }
  const std::string dir = directory_.string();
  if (fs::exists(directory_) && !fs::is_directory(directory_)) {
    throw std::invalid_argument("output '" + dir + "' exists and is not a directory");
  }
  if (mode_ == StartMode::fresh) {
    std::string found;
    for (const auto& name : run_files_) {
      if (fs::exists(file(name))) found += (found.empty() ? "" : ", ") + name;
    }
    if (!found.empty()) {
      throw std::invalid_argument("output directory '" + dir + "' already holds a run (" + found +
                                  "): resume it or start over (--resume, --force)");
    }
    return;
  }
  if (mode_ == StartMode::force) return;
  const auto path = checkpoint_path();
  try {
    checkpoint_ = load_checkpoint(path);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(std::string("cannot resume: ") + e.what());
  }
  if (check_layout) check_layout(*checkpoint_);
  const auto differences = parameter_differences(checkpoint_->parameters, parameters_);
  if (!differences.empty()) {
    std::string text;
    for (const auto& d : differences) text += (text.empty() ? "" : "; ") + d;
    throw DifferentRunError("checkpoint '" + path.string() + "' is from a different run: " + text);
  }
  for (const auto& name : required_on_resume) {
    if (!fs::exists(file(name))) throw std::invalid_argument("cannot resume: '" + file(name).string() + "' is missing");
  }
}

void RunDirectory::create() const {
  if (!enabled()) return;
  create_output_directory(directory_);
  std::error_code error;
  if (mode_ == StartMode::resume) return;
  for (const auto& name : run_files_) std::filesystem::remove(file(name), error);
}

void RunDirectory::save_checkpoint(Checkpoint c) const {
  c.parameters = parameters_;
  io::save_checkpoint(checkpoint_path(), c);
}

}  // namespace rheochaos::io

#pragma once
// Runs a command line through /bin/sh and captures exit code, stdout and stderr (for CLI tests).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rheochaos::testing {

struct ProcessResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  [[nodiscard]] int err_lines() const {
    int n = 0;
    for (char ch : err) n += ch == '\n';
    return n;
  }
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A fresh, unique temporary directory.
inline std::filesystem::path temp_dir(const std::string& tag) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("rheochaos-" + tag + "-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
  return pattern;
}

inline ProcessResult run_shell(const std::string& command) {
  const auto dir = temp_dir("proc");
  const auto out = dir / "out", err = dir / "err";
  const std::string full = command + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(full.c_str());
  ProcessResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out);
  result.err = slurp(err);
  std::filesystem::remove_all(dir);
  return result;
}

}  // namespace rheochaos::testing

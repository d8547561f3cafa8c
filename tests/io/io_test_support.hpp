#pragma once
// Small helpers of the io tests: a self-removing temporary directory and a shell runner.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rheochaos::io_test {

class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::string pattern = (std::filesystem::temp_directory_path() / ("rheochaos-io-" + tag + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

struct Shell {
  int exit_code = -1;
  std::string out;
};

// Runs a command through /bin/sh, capturing stdout and stderr together.
inline Shell run_shell(const std::string& command, const std::filesystem::path& scratch) {
  const auto out = scratch / "shell-output.txt";
  const std::string full = command + " >'" + out.string() + "' 2>&1 </dev/null";
  const int status = std::system(full.c_str());
  Shell result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(out);
  return result;
}

}  // namespace rheochaos::io_test

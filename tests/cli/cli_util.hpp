#pragma once
// Running the tools from the CLI tests: a shell command with stdin from a file, stdout and stderr
// captured (per-run files: ctest runs the test binaries in parallel).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

struct RunResult {
  int code;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline fs::path tmp() {
  fs::path p = fs::path(NGF_TEST_TMP) / "cli";
  fs::create_directories(p);
  return p;
}

// Runs cmd with sh (pipes allowed); exit code of the pipeline's last command (set -o pipefail is
// not POSIX: a pipeline's earlier failures show in the next tool's error instead).
inline RunResult sh(const std::string& cmd, const std::string& stdin_file = "/dev/null") {
  static int serial = 0;
  const std::string tag = std::to_string(::getpid()) + "." + std::to_string(serial++);
  const fs::path o = tmp() / ("stdout." + tag), e = tmp() / ("stderr." + tag);
  const std::string full = "{ " + cmd + " ; } < " + stdin_file + " > " + o.string() + " 2> " + e.string();
  const int st = std::system(full.c_str());
  RunResult r{WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
  fs::remove(o);
  fs::remove(e);
  return r;
}

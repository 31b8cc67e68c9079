#pragma once
// Running the tools from the CLI tests: a shell command with stdin from a file, stdout and stderr
// captured (per-run files: ctest runs the test binaries in parallel).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <vector>
#include <fstream>
#include <limits>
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

// A tool's TSV output as the CLI tests read it: the "# key = value" lines, the last "#name[unit]..."
// header's column names (units dropped), and the data rows as numbers (text cells as NaN). One parser for every CLI test.
struct Tsv {
  std::map<std::string, std::string> meta;
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  // index of a column by name; -1 if absent
  int find(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
  std::vector<double> column(const std::string& name) const {
    std::vector<double> c;
    const int k = find(name);
    if (k < 0) return c;
    for (const auto& r : rows) c.push_back(r[static_cast<std::size_t>(k)]);
    return c;
  }
};
inline Tsv parse_tsv(const std::string& text) {
  Tsv t;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.rfind("# ", 0) == 0) {
      const auto eq = line.find(" = ");
      if (eq != std::string::npos) t.meta[line.substr(2, eq - 2)] = line.substr(eq + 3);
      continue;
    }
    std::istringstream ls(line.substr(line[0] == '#' ? 1 : 0));
    std::vector<std::string> cells;
    std::string c;
    while (std::getline(ls, c, '\t')) cells.push_back(c);
    if (line[0] == '#') {
      t.names.clear();
      for (auto& n : cells) t.names.push_back(n.substr(0, n.find('[')));
      continue;
    }
    std::vector<double> row;
    for (auto& x : cells) {  // a text cell (a parameter's name) reads as NaN
      char* end = nullptr;
      const double v = std::strtod(x.c_str(), &end);
      row.push_back(end != x.c_str() && *end == '\0' ? v : std::numeric_limits<double>::quiet_NaN());
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

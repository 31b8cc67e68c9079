#pragma once
// Provenance lines that start every output: "# ngf-<tool> <version>" and the full command line.
#include <string>
#include <vector>

namespace ngf::core {

struct Provenance {
  std::string tool;          // e.g. "ngf-bin"
  std::string command_line;  // argv joined, shell-quoted where needed
  std::string header() const;  // "# ngf-bin 0.1.0\n# command: ...\n"
};

Provenance make_provenance(const std::string& tool, int argc, const char* const* argv);
std::string shell_quote(const std::string& arg);

}  // namespace ngf::core

#pragma once
// No tool writes over what it reads: each output a run will write is compared with each of its inputs,
// and with the run's other outputs, by the file it names (device and inode after following links, so a
// symbolic link, a hard link or "./a/../a" is caught), before anything is read or written.
#include <string>
#include <vector>

namespace ngf::io {

// The files of one run: what it reads and what it will write ("-" = a standard stream).
struct RunFiles {
  std::vector<std::string> inputs;
  std::vector<std::string> outputs;
  // directories the run writes files into: the names it will write there, and the endings of names it
  // may write (those that depend on data not read yet, e.g. a flow's name)
  struct Directory {
    std::string path;
    std::vector<std::string> names;
    std::vector<std::string> endings;
  };
  std::vector<Directory> output_dirs;
};

// Throws core::UsageError, one line naming both paths, when an output is one of the inputs or two
// outputs are the same file. Standard output counts as an output: redirected into an input file
// ("> input" after the shell has opened it, ">> input"), it is refused too.
void refuse_outputs_onto_inputs(const RunFiles& files);

// True when a and b name the same file (both must exist), or, where one does not exist yet, the same
// directory entry after resolving links.
bool same_file(const std::string& a, const std::string& b);

}  // namespace ngf::io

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
  // directories the run writes files into, with the endings of the names it may write there (the names
  // themselves may depend on data not read yet, e.g. a flow's name)
  struct Directory {
    std::string path;
    std::vector<std::string> endings;
  };
  std::vector<Directory> output_dirs;
};

// Throws core::UsageError, one line naming both paths, when an output is one of the inputs or two
// outputs are the same file. Standard output counts as an output: redirected into an input file
// ("> input" after the shell has opened it, ">> input"), it is refused too.
void refuse_outputs_onto_inputs(const RunFiles& files);

}  // namespace ngf::io

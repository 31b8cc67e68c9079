#pragma once
// Output that appears under its final name only when complete: written to a temporary file in the
// same directory and renamed on commit(); removed if never committed (error, exception, signal).
// A path that exists and is not a regular file (/dev/null, a FIFO) is written in place instead.
#include <string>
#include <utility>
#include <vector>

namespace ngf::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::string final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  const std::string& temp_path() const { return temp_; }
  const std::string& final_path() const { return final_; }
  void commit();  // rename temp -> final

 private:
  std::string final_, target_, temp_;  // target_: final_ with a symbolic link followed
  bool committed_ = false;
  bool direct_ = false;  // not a regular file: written in place
  int slot_ = -1;        // in the signal handler's list of temporary files
};

// The outputs of one run appear together or not at all. While an OutputSet is alive, an AtomicFile's
// commit() only finishes its temporary file; OutputSet::commit() renames them all into place, and an
// OutputSet destroyed without it (an error after the first output was written) removes them. A tool
// that writes several files (-o, a report, a figures directory) thus never leaves the first ones behind
// for a Makefile to take as done. Outputs to stdout are not held back.
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  // A directory of outputs (figures): its files are made in a staging directory beside it, written
  // there at once (a program may read them), and moved into dir on commit; dir itself is created only
  // then. Returns the staging directory.
  std::string stage_directory(const std::string& dir);
  void commit();
  // internal: AtomicFile::commit hands its finished temporary file over
  static bool hold(const std::string& temp, const std::string& target, int slot);

 private:
  struct Held {
    std::string temp, target;
    int slot;
  };
  std::vector<Held> held_;
  std::vector<std::pair<std::string, std::string>> staged_;  // staging directory, final directory
  bool committed_ = false;
};

// Writes text to path ("-": stdout) atomically: the file appears complete or not at all.
void write_text_output(const std::string& path, const std::string& text);

// Removes registered temporary files if the process is killed by SIGINT/SIGTERM/SIGHUP.
void install_cleanup_handlers();

}  // namespace ngf::io

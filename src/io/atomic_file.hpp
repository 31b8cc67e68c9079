#pragma once
// Output that appears under its final name only when complete: written to a temporary file in the
// same directory and renamed on commit(); removed if never committed (error, exception, signal).
// A path that exists and is not a regular file (/dev/null, a FIFO) is written in place instead.
#include <string>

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
};

// Writes text to path ("-": stdout) atomically: the file appears complete or not at all.
void write_text_output(const std::string& path, const std::string& text);

// Removes registered temporary files if the process is killed by SIGINT/SIGTERM/SIGHUP.
void install_cleanup_handlers();

// path is read through a memory mapping (MappedFile): if it shrinks meanwhile, the SIGBUS that follows
// ends the process with one line naming it and exit 1, the temporary output removed.
void note_mapped_input(const std::string& path);

}  // namespace ngf::io

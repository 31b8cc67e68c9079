#pragma once
// Typed errors. The library throws these and never prints; each tool's main prints
// "ngf-<tool>: <what()>" and exits non-zero.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace ngf::core {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Malformed or inconsistent input data; the message starts with "file:line:" or "file: frame N:".
class InputError : public Error {
 public:
  using Error::Error;
};
// Options that contradict each other or the data.
class UsageError : public Error {
 public:
  using Error::Error;
};
// The operating system refused (open, write, rename).
class IoError : public Error {
 public:
  using Error::Error;
};

// "file:line" for messages.
inline std::string at(const std::string& file, std::int64_t line) {
  return file + ":" + std::to_string(line);
}

}  // namespace ngf::core

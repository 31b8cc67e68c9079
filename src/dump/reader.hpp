#pragma once
// Frame-by-frame LAMMPS dump reading, split in two so that frames can be parsed in parallel:
// a Scanner cuts the stream into raw frames (header parsed, atom rows as bytes), and parse_frame
// turns a raw frame into a Frame. Memory is O(one frame) per frame in flight, whatever the stream's size.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/byte_source.hpp"
#include "dump/frame.hpp"

namespace ngf::dump {

struct RawFrame {
  enum class Kind { text, binary };
  FrameHeader header;
  Kind kind = Kind::text;
  std::vector<char> body;  // binary: natoms*ncols doubles; text: the rows, when not held in place
  // text: the rows in place in the scanner's block (body unused), the block kept alive with them
  std::shared_ptr<const void> rows_owner;
  const char* rows = nullptr;
  std::size_t rows_size = 0;
  std::string_view text() const {
    return rows ? std::string_view(rows, rows_size) : std::string_view(body.data(), body.size());
  }
};

class Scanner {
 public:
  virtual ~Scanner() = default;
  // Fills raw with the next frame; false at a clean end of the stream.
  virtual bool next(RawFrame& raw) = 0;
  virtual std::uint64_t bytes_in() const = 0;  // of the input file, for progress
};

// Text (plain, gz, zst, stdin) or binary, from the first bytes / extension of path.
std::unique_ptr<Scanner> open_scanner(const std::string& path, const ReaderOptions& opt);
// The same over any byte source (io::bytes_source for tests and fuzzers): text, or LAMMPS binary if asked.
std::unique_ptr<Scanner> open_scanner(std::unique_ptr<io::ByteSource> src, const ReaderOptions& opt, bool binary = false);

// Parses the atom rows. Throws InputError naming file and line.
void parse_frame(const RawFrame& raw, const ReaderOptions& opt, Frame& frame);

}  // namespace ngf::dump

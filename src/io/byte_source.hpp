#pragma once
// Byte streams behind a dump: plain files, stdin, gzip (zlib) and zstd, chosen by the first bytes,
// not by the file name, so a renamed or piped file is still read correctly.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace ngf::io {

enum class Compression { none, gzip, zstd };

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Reads up to n bytes; returns 0 only at the end of the stream. Throws InputError on corrupt data.
  virtual std::size_t read(char* buf, std::size_t n) = 0;
  const std::string& name() const { return name_; }
  // bytes read from the file or pipe so far (before decompression), for progress
  virtual std::uint64_t bytes_in() const = 0;
  Compression compression() const { return compression_; }

 protected:
  std::string name_;
  Compression compression_ = Compression::none;
};

// Opens path ("-" for stdin) and detects gzip/zstd by magic bytes.
std::unique_ptr<ByteSource> open_source(const std::string& path);
// The same over bytes in memory (tests, fuzzers, a caller's own buffer); name is used in messages.
std::unique_ptr<ByteSource> bytes_source(const std::string& name, std::string bytes);
// src with a look-ahead: its first bytes (after decompression) can be inspected before a reader takes
// the stream, which then reads them again (a format told apart by content on a pipe).
class PeekedSource : public ByteSource {
 public:
  explicit PeekedSource(ByteSource& inner);
  // up to n first bytes (fewer at the end of the stream), without consuming them
  const std::string& peek(std::size_t n);
  std::size_t read(char* buf, std::size_t n) override;
  std::uint64_t bytes_in() const override { return inner_.bytes_in(); }

 private:
  ByteSource& inner_;
  std::string ahead_;
  std::size_t pos_ = 0;
};

// Everything left in src, refusing more than limit bytes ("larger than … MiB: not <what>").
std::string read_all(ByteSource& src, std::size_t limit, const std::string& what);

}  // namespace ngf::io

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

}  // namespace ngf::io

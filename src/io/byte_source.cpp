#include "io/byte_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <vector>

#include "core/error.hpp"

namespace ngf::io {
namespace {

using core::InputError;
using core::IoError;

// Raw bytes (a file descriptor or a buffer in memory) with a small look-ahead, so the magic bytes can
// be inspected on a pipe.
class FdReader {
 public:
  virtual ~FdReader() = default;
  std::size_t read(char* buf, std::size_t n) {
    std::size_t got = 0;
    if (pos_ < peek_.size()) {
      got = std::min(n, peek_.size() - pos_);
      std::memcpy(buf, peek_.data() + pos_, got);
      pos_ += got;
      if (got == n) return got;
    }
    const std::size_t r = raw_read(buf + got, n - got);
    consumed_ += r;
    return got + r;
  }
  // First bytes of the stream, without consuming them.
  const std::vector<unsigned char>& peek(std::size_t n) {
    while (peek_.size() < n) {
      unsigned char tmp[16];
      const std::size_t r = raw_read(reinterpret_cast<char*>(tmp), std::min<std::size_t>(sizeof tmp, n - peek_.size()));
      if (r == 0) break;
      consumed_ += r;
      peek_.insert(peek_.end(), tmp, tmp + r);
    }
    return peek_;
  }
  std::uint64_t consumed() const { return consumed_; }

 protected:
  // up to n bytes; 0 only at the end
  virtual std::size_t raw_read(char* buf, std::size_t n) = 0;

 private:
  std::uint64_t consumed_ = 0;
  std::vector<unsigned char> peek_;
  std::size_t pos_ = 0;
};

class FileReader final : public FdReader {
 public:
  explicit FileReader(const std::string& path) : path_(path) {
    if (path == "-") {
      fd_ = 0;
    } else {
      fd_ = ::open(path.c_str(), O_RDONLY);
      if (fd_ < 0) throw IoError(path + ": cannot open: " + std::strerror(errno));
#ifdef POSIX_FADV_SEQUENTIAL
      ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
#endif
    }
  }
  ~FileReader() override {
    if (fd_ > 0) ::close(fd_);
  }
  FileReader(const FileReader&) = delete;
  FileReader& operator=(const FileReader&) = delete;

 protected:
  std::size_t raw_read(char* buf, std::size_t n) override {
    for (;;) {
      const ssize_t r = ::read(fd_, buf, n);
      if (r >= 0) return static_cast<std::size_t>(r);
      if (errno != EINTR) throw IoError(path_ + ": read error: " + std::strerror(errno));
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

class MemoryReader final : public FdReader {
 public:
  explicit MemoryReader(std::string bytes) : bytes_(std::move(bytes)) {}

 protected:
  std::size_t raw_read(char* buf, std::size_t n) override {
    const std::size_t k = std::min(n, bytes_.size() - pos_);
    std::memcpy(buf, bytes_.data() + pos_, k);
    pos_ += k;
    return k;
  }

 private:
  std::string bytes_;
  std::size_t pos_ = 0;
};

class PlainSource final : public ByteSource {
 public:
  PlainSource(std::unique_ptr<FdReader> fd, std::string name) : fd_(std::move(fd)) { name_ = std::move(name); }
  std::size_t read(char* buf, std::size_t n) override { return fd_->read(buf, n); }
  std::uint64_t bytes_in() const override { return fd_->consumed(); }

 private:
  std::unique_ptr<FdReader> fd_;
};

constexpr std::size_t kInChunk = 1 << 18;

class GzipSource final : public ByteSource {
 public:
  GzipSource(std::unique_ptr<FdReader> fd, std::string name) : fd_(std::move(fd)), in_(kInChunk) {
    name_ = std::move(name);
    compression_ = Compression::gzip;
    std::memset(&zs_, 0, sizeof zs_);
    if (inflateInit2(&zs_, 15 + 32) != Z_OK) throw core::Error(name_ + ": zlib initialisation failed");
  }
  ~GzipSource() override { inflateEnd(&zs_); }
  std::uint64_t bytes_in() const override { return fd_->consumed(); }

  std::size_t read(char* buf, std::size_t n) override {
    if (done_) return 0;
    zs_.next_out = reinterpret_cast<Bytef*>(buf);
    zs_.avail_out = static_cast<uInt>(n);
    while (zs_.avail_out == n) {
      if (zs_.avail_in == 0) {
        std::size_t got = fd_->read(in_.data(), in_.size());
        if (got == 0) {
          if (!member_ended_) throw InputError(name_ + ": truncated gzip stream (unexpected end of file)");
          done_ = true;
          break;
        }
        zs_.next_in = reinterpret_cast<Bytef*>(in_.data());
        zs_.avail_in = static_cast<uInt>(got);
      }
      if (member_ended_) {  // a further gzip member follows (concatenated .gz files)
        inflateReset(&zs_);
        member_ended_ = false;
      }
      int rc = inflate(&zs_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END) {
        member_ended_ = true;
      } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
        throw InputError(name_ + ": corrupt gzip data (" + (zs_.msg ? zs_.msg : "inflate error") + ")");
      }
    }
    return n - zs_.avail_out;
  }

 private:
  std::unique_ptr<FdReader> fd_;
  std::vector<char> in_;
  z_stream zs_;
  bool member_ended_ = false;
  bool done_ = false;
};

class ZstdSource final : public ByteSource {
 public:
  ZstdSource(std::unique_ptr<FdReader> fd, std::string name)
      : fd_(std::move(fd)), in_(ZSTD_DStreamInSize()), ds_(ZSTD_createDStream()) {
    name_ = std::move(name);
    compression_ = Compression::zstd;
    if (!ds_) throw core::Error(name_ + ": zstd initialisation failed");
    ZSTD_initDStream(ds_);
  }
  ~ZstdSource() override { ZSTD_freeDStream(ds_); }
  std::uint64_t bytes_in() const override { return fd_->consumed(); }

  std::size_t read(char* buf, std::size_t n) override {
    ZSTD_outBuffer out{buf, n, 0};
    while (out.pos == 0) {
      if (inb_.pos == inb_.size) {
        std::size_t got = fd_->read(in_.data(), in_.size());
        if (got == 0) {
          if (!frame_complete_) throw InputError(name_ + ": truncated zstd stream (unexpected end of file)");
          return 0;
        }
        inb_ = ZSTD_inBuffer{in_.data(), got, 0};
      }
      std::size_t rc = ZSTD_decompressStream(ds_, &out, &inb_);
      if (ZSTD_isError(rc)) throw InputError(name_ + ": corrupt zstd data (" + ZSTD_getErrorName(rc) + ")");
      frame_complete_ = (rc == 0);
    }
    return out.pos;
  }

 private:
  std::unique_ptr<FdReader> fd_;
  std::vector<char> in_;
  ZSTD_inBuffer inb_{nullptr, 0, 0};
  ZSTD_DStream* ds_;
  bool frame_complete_ = true;
};

}  // namespace

namespace {
std::unique_ptr<ByteSource> detect(std::unique_ptr<FdReader> fd, const std::string& name) {
  const auto& m = fd->peek(4);
  if (m.size() >= 2 && m[0] == 0x1f && m[1] == 0x8b) return std::make_unique<GzipSource>(std::move(fd), name);
  if (m.size() >= 4 && m[0] == 0x28 && m[1] == 0xb5 && m[2] == 0x2f && m[3] == 0xfd)
    return std::make_unique<ZstdSource>(std::move(fd), name);
  return std::make_unique<PlainSource>(std::move(fd), name);
}
}  // namespace

std::unique_ptr<ByteSource> open_source(const std::string& path) {
  return detect(std::make_unique<FileReader>(path), path == "-" ? std::string("<stdin>") : path);
}

std::unique_ptr<ByteSource> bytes_source(const std::string& name, std::string bytes) {
  return detect(std::make_unique<MemoryReader>(std::move(bytes)), name);
}

PeekedSource::PeekedSource(ByteSource& inner) : inner_(inner) {
  name_ = inner.name();
  compression_ = inner.compression();
}

const std::string& PeekedSource::peek(std::size_t n) {
  char buf[256];
  while (ahead_.size() < n) {
    const std::size_t r = inner_.read(buf, std::min(sizeof buf, n - ahead_.size()));
    if (r == 0) break;
    ahead_.append(buf, r);
  }
  return ahead_;
}

std::size_t PeekedSource::read(char* buf, std::size_t n) {
  if (pos_ < ahead_.size()) {
    const std::size_t got = std::min(n, ahead_.size() - pos_);
    std::memcpy(buf, ahead_.data() + pos_, got);
    pos_ += got;
    return got;
  }
  return inner_.read(buf, n);
}

std::string read_all(ByteSource& src, std::size_t limit, const std::string& what) {
  std::string text;
  char buf[1 << 14];
  for (std::size_t n; (n = src.read(buf, sizeof buf)) > 0;) {
    text.append(buf, n);
    if (text.size() > limit)
      throw core::InputError(src.name() + ": larger than " + std::to_string(limit >> 20) + " MiB: not " + what);
  }
  return text;
}

}  // namespace ngf::io

#include "dump/reader.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <string_view>

#include "core/error.hpp"
#include "core/number.hpp"

namespace ngf::dump {

using core::InputError;

std::string FrameHeader::where() const {
  if (line > 0) return core::at(source, line);
  return source + ": frame " + std::to_string(index);
}

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    std::size_t j = i;
    while (j < s.size() && !is_space(s[j])) ++j;
    if (j > i) out.emplace_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

template <class T>
bool parse_int(std::string_view s, T& v) {
  const auto x = core::integer_field<T>(s);
  if (x) v = *x;
  return x.has_value();
}

bool parse_double(std::string_view s, double& v) {
  const auto x = core::number_field(s);
  if (x) v = *x;
  return x.has_value();
}

constexpr std::size_t kBlock = std::size_t{8} << 20;  // bytes per block of text (a frame larger gets a larger one)
constexpr std::size_t kRead = std::size_t{1} << 20;   // bytes per read(): scanned while still in the cache
constexpr std::size_t kSpareBlocks = 2;                // free blocks kept for reuse
constexpr std::size_t kMaxHeaderLine = 1 << 16;

// ---------------------------------------------------------------- text
// The text is read into blocks that frames share: a frame's rows are handed on in place (a view and a
// reference to their block), so the parsing threads read the bytes read() put there, with no copy
// through this thread, and memory is the blocks that frames in flight hold, whatever the file's size
// (a memory mapping made the file's every page count in RSS and cost a page fault per 4 KiB in this
// thread's newline search). Blocks no frame holds any more are reused: fresh memory is faulted in too.
class TextScanner final : public Scanner {
 public:
  TextScanner(std::unique_ptr<io::ByteSource> src, const ReaderOptions& opt) : src_(std::move(src)), opt_(opt) {
    block_ = take_block(kBlock);
    base_ = block_->data();
  }
  std::uint64_t bytes_in() const override { return src_->bytes_in(); }

  bool next(RawFrame& raw) override {
    raw.kind = RawFrame::Kind::text;
    FrameHeader& h = raw.header;
    h = FrameHeader{};
    h.source = src_->name();
    bool have_timestep = false, have_natoms = false, have_box = false;
    std::string_view line;
    for (;;) {
      if (!getline(line)) {
        if (!started_) return false;  // clean end between frames
        throw InputError(core::at(h.source, line_) + ": truncated frame header (end of file before ITEM: ATOMS)");
      }
      if (!started_) {
        if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;  // trailing blank lines
        started_ = true;
        h.line = line_;
      }
      if (line.rfind("ITEM:", 0) != 0)
        throw InputError(core::at(h.source, line_) + ": expected an 'ITEM:' line, found '" + clip(line) + "'");
      std::string_view item = line.substr(5);
      while (!item.empty() && is_space(item.front())) item.remove_prefix(1);
      if (item.rfind("TIMESTEP", 0) == 0) {
        std::string_view v = value_line(h, "TIMESTEP");
        if (!parse_int(v, h.timestep))
          throw InputError(core::at(h.source, line_) + ": expected an integer timestep, found '" + clip(v) + "'");
        have_timestep = true;
      } else if (item.rfind("TIME", 0) == 0) {
        std::string_view v = value_line(h, "TIME");
        if (!parse_double(v, h.time))
          throw InputError(core::at(h.source, line_) + ": expected a finite time, found '" + clip(v) + "'");
        h.has_time = true;
      } else if (item.rfind("UNITS", 0) == 0) {
        h.units = std::string(core::strip_blanks(value_line(h, "UNITS")));
      } else if (item.rfind("NUMBER OF ATOMS", 0) == 0) {
        std::string_view v = value_line(h, "NUMBER OF ATOMS");
        if (!parse_int(v, h.natoms) || h.natoms < 0)
          throw InputError(core::at(h.source, line_) + ": expected a non-negative atom count, found '" + clip(v) + "'");
        if (h.natoms > opt_.max_atoms)
          throw InputError(core::at(h.source, line_) + ": atom count " + std::to_string(h.natoms) +
                           " exceeds the limit of " + std::to_string(opt_.max_atoms));
        have_natoms = true;
      } else if (item.rfind("BOX BOUNDS", 0) == 0) {
        auto words = split_words(item.substr(10));
        for (const auto& w : words)
          if (w == "xy" || w == "xz" || w == "yz")
            throw InputError(core::at(h.source, line_) +
                             ": triclinic box: only orthogonal boxes are supported (planar layers need a flat cell)");
        for (std::size_t i = 0; i < words.size(); ++i) h.box.boundary += (i ? " " : "") + words[i];
        for (int a = 0; a < 3; ++a) {
          std::string_view v = value_line(h, "BOX BOUNDS");
          auto nums = split_words(v);
          if (nums.size() != 2 || !parse_double(nums[0], h.box.lo[a]) || !parse_double(nums[1], h.box.hi[a]))
            throw InputError(core::at(h.source, line_) + ": expected 'lo hi' box bounds, found '" + clip(v) + "'");
          if (!(h.box.hi[a] > h.box.lo[a]))
            throw InputError(core::at(h.source, line_) + ": box has zero or negative extent along " +
                             std::string(1, "xyz"[a]));
        }
        have_box = true;
      } else if (item.rfind("ATOMS", 0) == 0) {
        h.columns = split_words(item.substr(5));
        if (!have_timestep || !have_natoms || !have_box)
          throw InputError(core::at(h.source, line_) + ": ITEM: ATOMS before " +
                           (!have_timestep ? "ITEM: TIMESTEP" : !have_natoms ? "ITEM: NUMBER OF ATOMS" : "ITEM: BOX BOUNDS"));
        if (h.columns.empty()) throw InputError(core::at(h.source, line_) + ": ITEM: ATOMS names no columns");
        break;
      } else {
        throw InputError(core::at(h.source, line_) + ": unknown dump item '" + clip(line) + "'");
      }
    }
    h.body_line = line_ + 1;
    read_rows(raw);
    started_ = false;
    return true;
  }

 private:
  static std::string clip(std::string_view s) {
    std::string out(s.substr(0, 60));
    if (s.size() > 60) out += "...";
    return out;
  }

  std::string_view value_line(const FrameHeader& h, const char* item) {
    std::string_view v;
    if (!getline(v))
      throw InputError(core::at(h.source, line_) + ": truncated frame header (end of file after ITEM: " + item + ")");
    return v;
  }

  // not a std::vector: its zeroing of 8 MiB per block showed in the profile
  struct Block {
    explicit Block(std::size_t n) : bytes(new char[n]), size(n) {}
    char* data() { return bytes.get(); }
    std::unique_ptr<char[]> bytes;
    std::size_t size;
  };

  // A block of at least n bytes that no frame holds: a spare one if there is one, else a new one.
  std::shared_ptr<Block> take_block(std::size_t n) {
    for (auto it = blocks_.begin(); it != blocks_.end(); ++it)
      if (it->use_count() == 1 && (*it)->size >= n) {
        // the last frame that held it was released by a worker thread: its reads happen before ours
        std::atomic_thread_fence(std::memory_order_acquire);
        return *it;
      }
    std::size_t spare = 0;  // free blocks too small for n: dropped beyond a few
    for (auto it = blocks_.begin(); it != blocks_.end();)
      if (it->use_count() == 1 && ++spare > kSpareBlocks)
        it = blocks_.erase(it);
      else
        ++it;
    blocks_.push_back(std::make_shared<Block>(n));
    return blocks_.back();
  }

  // Reads more bytes after end_, keeping the bytes from keep on (a frame's rows so far, or the unread
  // rest); moves them to the start of another block when this one is full (offset keep becomes 0: the
  // caller sees base_ change). False at the end of input.
  bool fill(std::size_t keep) {
    if (eof_) return false;
    if (end_ == block_->size) {
      const std::size_t kept = end_ - keep;
      std::shared_ptr<Block> next = take_block(std::max(kBlock, 2 * kept));
      std::memcpy(next->data(), base_ + keep, kept);
      block_ = std::move(next);
      base_ = block_->data();
      pos_ -= keep;
      end_ = kept;
    }
    const std::size_t got = src_->read(block_->data() + end_, std::min(kRead, block_->size - end_));
    if (got == 0) {
      eof_ = true;
      return false;
    }
    end_ += got;
    return true;
  }
  bool fill() { return fill(pos_); }

  // Next line without its '\n'; a final line without '\n' counts.
  bool getline(std::string_view& out) {
    for (;;) {
      const char* b = base_ + pos_;
      const void* nl = std::memchr(b, '\n', std::min(end_ - pos_, kMaxHeaderLine + 1));
      if (nl) {
        std::size_t len = static_cast<const char*>(nl) - b;
        out = std::string_view(b, len);
        pos_ += len + 1;
        ++line_;
        return true;
      }
      if (end_ - pos_ > kMaxHeaderLine)
        throw InputError(core::at(src_->name(), line_ + 1) + ": header line longer than " +
                         std::to_string(kMaxHeaderLine) + " bytes");
      if (!fill()) {
        if (end_ > pos_) {
          out = std::string_view(base_ + pos_, end_ - pos_);
          pos_ = end_;
          ++line_;
          return true;
        }
        return false;
      }
    }
  }

  // Hands on natoms rows in place, counting newlines with memchr.
  void read_rows(RawFrame& raw) {
    const FrameHeader& h = raw.header;
    raw.body.clear();
    raw.rows_owner.reset();
    raw.rows = nullptr;
    raw.rows_size = 0;
    std::size_t start = pos_;  // the frame's first row, in the current block
    std::int64_t remaining = h.natoms;
    bool last_unterminated = false;
    while (remaining > 0) {
      const char* e = base_ + end_;
      const char* p = base_ + pos_;
      while (remaining > 0) {
        const void* nl = std::memchr(p, '\n', e - p);
        if (!nl) break;
        p = static_cast<const char*>(nl) + 1;
        --remaining;
      }
      pos_ = static_cast<std::size_t>(p - base_);
      if (remaining == 0) break;
      const char* const before = base_;
      const bool more = fill(start);
      if (base_ != before) start = 0;  // the rows so far moved to the new block's start
      if (!more) {
        if (remaining == 1 && end_ > pos_) {  // a final row without its newline
          pos_ = end_;
          remaining = 0;
          last_unterminated = true;
        }
        break;
      }
    }
    if (remaining > 0)
      throw InputError(h.where() + ": truncated frame at timestep " + std::to_string(h.timestep) + ": expected " +
                       std::to_string(h.natoms) + " atom rows, found " + std::to_string(h.natoms - remaining));
    if (last_unterminated) {  // rare: copied, to give the row its newline
      raw.body.assign(base_ + start, base_ + pos_);
      raw.body.push_back('\n');
    } else {
      raw.rows_owner = block_;
      raw.rows = base_ + start;
      raw.rows_size = pos_ - start;
    }
    line_ += h.natoms;
  }

  std::unique_ptr<io::ByteSource> src_;
  ReaderOptions opt_;
  std::vector<std::shared_ptr<Block>> blocks_;  // every block made, in use by frames or spare
  std::shared_ptr<Block> block_;                // the one being read into
  const char* base_ = nullptr;                  // block_->data()
  std::size_t pos_ = 0, end_ = 0;
  std::int64_t line_ = 0;
  bool eof_ = false;
  bool started_ = false;
};

// ---------------------------------------------------------------- binary
// Layout of LAMMPS binary dumps (dump custom *.bin, as read by tools/binary2txt): optional magic
// (bigint -len, "DUMPCUSTOM", int endian, int revision), then per frame: bigint ntimestep,
// bigint natoms, int triclinic, int boundary[6], 6 doubles box (+3 tilt if triclinic), int size_one,
// [revision >= 2: int len + unit style, char time flag (+ double time), int len + column names],
// int nchunk, then nchunk x (int n, n doubles).
class BinaryScanner final : public Scanner {
 public:
  BinaryScanner(std::unique_ptr<io::ByteSource> src, const ReaderOptions& opt) : src_(std::move(src)), opt_(opt) {}
  std::uint64_t bytes_in() const override { return src_->bytes_in(); }

  bool next(RawFrame& raw) override {
    raw.kind = RawFrame::Kind::binary;
    FrameHeader& h = raw.header;
    h = FrameHeader{};
    h.source = src_->name();
    h.index = frame_;
    std::int64_t ts;
    std::size_t got = read_some(&ts, sizeof ts);
    if (got == 0) return false;
    if (got != sizeof ts) truncated(h);
    if (ts < 0) {  // magic string header
      std::int64_t len = -ts;
      if (len > 64) bad(h, "implausible magic string length");
      std::string magic(static_cast<std::size_t>(len), '\0');
      read_exact(h, magic.data(), magic.size());
      if (magic != "DUMPCUSTOM" && magic != "DUMPATOM")
        bad(h, "unknown magic string '" + magic + "' (expected DUMPCUSTOM)");
      int endian, rev;
      read_exact(h, &endian, sizeof endian);
      read_exact(h, &rev, sizeof rev);
      if (endian != 1) bad(h, "written with the other byte order");
      revision_ = rev;
      read_exact(h, &ts, sizeof ts);
    }
    h.timestep = ts;
    read_exact(h, &h.natoms, sizeof h.natoms);
    if (h.natoms < 0 || h.natoms > opt_.max_atoms)
      bad(h, "atom count " + std::to_string(h.natoms) + " is negative or exceeds the limit of " +
                 std::to_string(opt_.max_atoms));
    int triclinic;
    read_exact(h, &triclinic, sizeof triclinic);
    if (triclinic) bad(h, "triclinic box: only orthogonal boxes are supported");
    int bnd[6];
    read_exact(h, bnd, sizeof bnd);
    const char codes[] = "pfsm";
    for (int a = 0; a < 3; ++a) {
      if (a) h.box.boundary += ' ';
      for (int s = 0; s < 2; ++s) h.box.boundary += (bnd[2 * a + s] >= 0 && bnd[2 * a + s] < 4) ? codes[bnd[2 * a + s]] : '?';
    }
    double b[6];
    read_exact(h, b, sizeof b);
    for (int a = 0; a < 3; ++a) {
      h.box.lo[a] = b[2 * a];
      h.box.hi[a] = b[2 * a + 1];
      if (!(std::isfinite(b[2 * a]) && std::isfinite(b[2 * a + 1]) && b[2 * a + 1] > b[2 * a]))
        bad(h, std::string("box has zero, negative or non-finite extent along ") + "xyz"[a]);
    }
    int size_one;
    read_exact(h, &size_one, sizeof size_one);
    if (size_one <= 0 || size_one > 4096) bad(h, "implausible number of columns " + std::to_string(size_one));
    if (revision_ >= 2) {
      int len;
      read_exact(h, &len, sizeof len);
      if (len < 0 || len > 4096) bad(h, "implausible unit-style length");
      std::string units(static_cast<std::size_t>(len), '\0');
      read_exact(h, units.data(), units.size());
      h.units = units;
      char tflag;
      read_exact(h, &tflag, 1);
      if (tflag) {
        read_exact(h, &h.time, sizeof h.time);
        h.has_time = true;
      }
      read_exact(h, &len, sizeof len);
      if (len < 0 || len > (1 << 20)) bad(h, "implausible column-header length");
      std::string cols(static_cast<std::size_t>(len), '\0');
      read_exact(h, cols.data(), cols.size());
      h.columns = split_words(cols);
    } else {
      h.columns = opt_.binary_columns;
    }
    if (h.columns.size() != static_cast<std::size_t>(size_one))
      bad(h, "frame has " + std::to_string(size_one) + " columns but " + std::to_string(h.columns.size()) +
                 " column names are known",
          revision_ < 2 ? core::Remedy::give_binary_columns : core::Remedy::none);
    int nchunk;
    read_exact(h, &nchunk, sizeof nchunk);
    if (nchunk < 0) bad(h, "negative chunk count");
    const std::int64_t want = h.natoms * size_one;
    raw.body.clear();
    std::int64_t have = 0;
    for (int c = 0; c < nchunk; ++c) {
      int n;
      read_exact(h, &n, sizeof n);
      if (n < 0 || have + n > want) bad(h, "chunk sizes disagree with the atom count");
      raw.body.resize(static_cast<std::size_t>(have + n) * sizeof(double));
      read_exact(h, raw.body.data() + have * sizeof(double), static_cast<std::size_t>(n) * sizeof(double));
      have += n;
    }
    if (have != want)
      bad(h, "expected " + std::to_string(h.natoms) + " atoms x " + std::to_string(size_one) + " values, found " +
                 std::to_string(have) + " values");
    ++frame_;
    return true;
  }

 private:
  [[noreturn]] void bad(const FrameHeader& h, const std::string& what, core::Remedy remedy = core::Remedy::none) {
    throw InputError(h.source + ": frame " + std::to_string(frame_) + ": " + what, remedy);
  }
  [[noreturn]] void truncated(const FrameHeader& h) { bad(h, "truncated binary frame (unexpected end of file)"); }
  std::size_t read_some(void* p, std::size_t n) {
    std::size_t got = 0;
    while (got < n) {
      std::size_t r = src_->read(static_cast<char*>(p) + got, n - got);
      if (r == 0) break;
      got += r;
    }
    return got;
  }
  void read_exact(const FrameHeader& h, void* p, std::size_t n) {
    if (read_some(p, n) != n) truncated(h);
  }

  std::unique_ptr<io::ByteSource> src_;
  ReaderOptions opt_;
  int revision_ = 1;
  std::int64_t frame_ = 0;
};

bool ends_with(const std::string& s, const std::string& suf) {
  return s.size() >= suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0;
}

}  // namespace

std::array<int, 3> axis_permutation(int a) {
  if (a == 2) return {0, 1, 2};
  if (a == 1) return {0, 2, 1};
  if (a == 0) return {2, 1, 0};
  throw core::UsageError("the layers' normal must be axis x, y or z");
}

std::array<double, 3> to_layer_frame(const std::array<double, 3>& v, int a) {
  const auto p = axis_permutation(a);
  return {v[p[0]], v[p[1]], v[p[2]]};
}

ColumnMap map_columns(const std::vector<std::string>& cols, const ReaderOptions& opt, const std::string& where) {
  ColumnMap m;
  const auto p = axis_permutation(opt.normal_axis);
  const std::string h = axis_name(opt.normal_axis);  // the layers' normal: the height column
  auto find = [&](const std::string& name) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == name) return static_cast<int>(i);
    return -1;
  };
  m.id = find("id");
  m.type = find("type");
  m.diameter = find("diameter");
  m.radius = find("radius");
  m.mass = find("mass");
  if ((m.z = find(h)) >= 0) {
    m.height = ColumnMap::Height::plain;
  } else if ((m.z = find(h + "u")) >= 0) {
    m.height = ColumnMap::Height::unwrapped;
  } else if ((m.z = find(h + "s")) >= 0) {
    m.height = ColumnMap::Height::scaled;
  }
  if (opt.positions) {  // box coordinates, or scaled ones (a cylinder's axis lies in a box that is not periodic across it)
    for (int a = 0; a < 2; ++a) {
      int& c = a == 0 ? m.x : m.y;
      bool& scaled = a == 0 ? m.x_scaled : m.y_scaled;
      if ((c = find(axis_name(p[a]))) < 0 && (c = find(std::string(axis_name(p[a])) + "s")) >= 0) scaled = true;
    }
  }
  m.vx = find(std::string("v") + axis_name(p[0]));
  m.vy = find(std::string("v") + axis_name(p[1]));
  m.vz = find(std::string("v") + axis_name(p[2]));
  std::string missing;
  auto need = [&](int idx, const char* name) {
    if (idx < 0) missing += std::string(missing.empty() ? "" : ", ") + name;
  };
  need(m.id, "id");
  need(m.type, "type");
  if (m.diameter < 0 && m.radius < 0) need(-1, "diameter or radius");
  need(m.z, (h + " (or " + h + "u, " + h + "s)").c_str());
  if (opt.positions) {
    need(m.x, (std::string(axis_name(p[0])) + " (or " + axis_name(p[0]) + "s)").c_str());
    need(m.y, (std::string(axis_name(p[1])) + " (or " + axis_name(p[1]) + "s)").c_str());
  }
  need(m.vx, ("v" + std::string(axis_name(p[0]))).c_str());
  need(m.vy, ("v" + std::string(axis_name(p[1]))).c_str());
  need(m.vz, ("v" + std::string(axis_name(p[2]))).c_str());
  std::string prefix = opt.stress_prefix;
  if (prefix.empty()) {
    for (const auto& c : cols)
      if (c.size() > 5 && c.rfind("c_", 0) == 0 && ends_with(c, "[1]")) {
        prefix = c.substr(0, c.size() - 3);
        break;
      }
  }
  if (!prefix.empty()) {
    // LAMMPS order xx yy zz xy xz yz; component (i, j) of the layers' frame is the dump's (p[i], p[j]).
    // The off-diagonals are taken as symmetric: LAMMPS stores dx*fy, dx*fz, dy*fz only.
    auto lammps_index = [](int i, int j) {
      if (i == j) return i;
      const int lo = std::min(i, j), hi = std::max(i, j);
      return lo == 0 ? (hi == 1 ? 3 : 4) : 5;
    };
    static const int comp[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    for (int k = 0; k < 6; ++k)
      m.stress[k] = find(prefix + "[" + std::to_string(lammps_index(p[comp[k][0]], p[comp[k][1]]) + 1) + "]");
    bool all = true;
    for (int k = 0; k < 6; ++k) all = all && m.stress[k] >= 0;
    if (!all) {
      if (opt.require_stress) need(-1, (prefix + "[1..6]").c_str());
      m.stress.fill(-1);
    }
  } else if (opt.require_stress) {
    need(-1, "per-atom stress c_*[1..6]");
  }
  if (!missing.empty())
    throw InputError(where + ": missing required dump column(s): " + missing,
                     opt.require_stress && !m.has_stress() ? core::Remedy::give_stress_columns : core::Remedy::none);
  return m;
}

std::unique_ptr<Scanner> open_scanner(std::unique_ptr<io::ByteSource> src, const ReaderOptions& opt, bool binary) {
  if (binary && src->compression() == io::Compression::none)
    return std::make_unique<BinaryScanner>(std::move(src), opt);
  return std::make_unique<TextScanner>(std::move(src), opt);
}

std::unique_ptr<Scanner> open_scanner(const std::string& path, const ReaderOptions& opt) {
  auto src = io::open_source(path);
  if (src->compression() == io::Compression::none && ends_with(path, ".bin"))
    return std::make_unique<BinaryScanner>(std::move(src), opt);
  return std::make_unique<TextScanner>(std::move(src), opt);
}

void parse_frame(const RawFrame& raw, const ReaderOptions& opt, Frame& f) {
  const FrameHeader& h = raw.header;
  auto& pc = f.cache;
  if (!pc.valid || pc.columns != h.columns) {
    pc.valid = false;
    pc.map = map_columns(h.columns, opt, h.where());
    pc.columns = h.columns;
    pc.valid = true;
  }
  const ColumnMap& m = pc.map;
  const std::size_t n = static_cast<std::size_t>(h.natoms);
  const std::size_t ncol = h.columns.size();
  f.header = h;
  if (opt.normal_axis != 2) {  // the box in the layers' frame
    const auto p = axis_permutation(opt.normal_axis);
    for (int i = 0; i < 3; ++i) {
      f.header.box.lo[i] = h.box.lo[p[i]];
      f.header.box.hi[i] = h.box.hi[p[i]];
    }
    if (pc.boundary_in != h.box.boundary) {  // the boundary text changes rarely: permute it once
      const auto b = split_words(h.box.boundary);
      pc.boundary_in = h.box.boundary;
      pc.boundary_out = b.size() == 3 ? b[p[0]] + " " + b[p[1]] + " " + b[p[2]] : h.box.boundary;
    }
    f.header.box.boundary = pc.boundary_out;
  }
  pc.id.resize(n);
  pc.type.resize(n);
  f.id.resize(n);
  f.type.resize(n);
  f.diameter.resize(n);
  f.z.resize(n);
  if (m.x >= 0) f.x.resize(n), f.y.resize(n);
  else f.x.clear(), f.y.clear();
  f.vx.resize(n);
  f.vy.resize(n);
  f.vz.resize(n);
  if (m.mass >= 0)
    f.mass.resize(n);
  else
    f.mass.clear();
  for (int k = 0; k < 6; ++k) {
    if (m.has_stress())
      f.stress[k].resize(n);
    else
      f.stress[k].clear();
  }
  auto& dest = pc.dest;
  dest.assign(ncol, nullptr);
  pc.hints.assign(ncol, core::ColumnHint{});  // each column tries the fast path again in each frame
  core::ColumnHint* const hints = pc.hints.data();
  dest[m.id] = pc.id.data();
  dest[m.type] = pc.type.data();
  dest[m.diameter >= 0 ? m.diameter : m.radius] = f.diameter.data();  // radius doubled below
  if (m.mass >= 0) dest[m.mass] = f.mass.data();
  dest[m.z] = f.z.data();
  if (m.x >= 0) dest[m.x] = f.x.data(), dest[m.y] = f.y.data();
  dest[m.vx] = f.vx.data();
  dest[m.vy] = f.vy.data();
  dest[m.vz] = f.vz.data();
  if (m.has_stress())
    for (int k = 0; k < 6; ++k) dest[m.stress[k]] = f.stress[k].data();

  if (raw.kind == RawFrame::Kind::binary) {
    const double* v = reinterpret_cast<const double*>(raw.body.data());
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t c = 0; c < ncol; ++c) {
        double x;
        std::memcpy(&x, v + i * ncol + c, sizeof x);
        if (!std::isfinite(x))
          throw InputError(h.where() + ": atom row " + std::to_string(i + 1) + ", column " + h.columns[c] +
                           ": value is not finite");
        if (dest[c]) dest[c][i] = x;
      }
  } else {
    const std::string_view text = raw.text();
    const char* p = text.data();
    const char* e = p + text.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t line = h.body_line + static_cast<std::int64_t>(i);
      if (e - p >= 5 && std::memcmp(p, "ITEM:", 5) == 0)
        throw InputError(core::at(h.source, line) + ": found 'ITEM:' where atom row " + std::to_string(i + 1) + " of " +
                         std::to_string(n) + " was expected (the atom count disagrees with the rows)");
      for (std::size_t c = 0; c < ncol; ++c) {
        while (p < e && (*p == ' ' || *p == '\t')) ++p;
        if (p == e || *p == '\n' || *p == '\r')
          throw InputError(core::at(h.source, line) + ": expected " + std::to_string(ncol) + " columns, found " +
                           std::to_string(c));
        double x;
        const char* q = dest[c] ? core::scan_number(p, e, x, hints[c]) : core::check_number(p, e, hints[c]);
        if (!q || (q < e && !(*q == ' ' || *q == '\t' || *q == '\n' || *q == '\r'))) {
          const char* t = p;
          while (t < e && !(*t == ' ' || *t == '\t' || *t == '\n' || *t == '\r')) ++t;
          throw InputError(core::at(h.source, line) + ": column " + std::to_string(c + 1) + " (" + h.columns[c] +
                           "): '" + std::string(p, std::min<std::ptrdiff_t>(t - p, 40)) + "' is not a finite number");
        }
        if (dest[c]) dest[c][i] = x;
        p = q;
      }
      while (p < e && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
      if (p < e && *p != '\n') {
        std::size_t extra = 0;
        while (p < e && *p != '\n') {
          while (p < e && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
          if (p < e && *p != '\n') {
            ++extra;
            while (p < e && !(*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
          }
        }
        throw InputError(core::at(h.source, line) + ": expected " + std::to_string(ncol) + " columns, found " +
                         std::to_string(ncol + extra));
      }
      ++p;
    }
  }
  const double zlo = f.header.box.lo[2], lz = f.header.box.length(2);
  for (std::size_t i = 0; i < n; ++i) {
    // range first: casting an out-of-range double to an integer is undefined
    const bool ok = std::fabs(pc.id[i]) < 9e15 && std::fabs(pc.type[i]) < 2e9 && pc.id[i] == std::trunc(pc.id[i]) &&
                    pc.type[i] == std::trunc(pc.type[i]);
    if (!ok) throw InputError(h.where() + ": atom row " + std::to_string(i + 1) + ": id and type must be integers");
    f.id[i] = static_cast<std::int64_t>(pc.id[i]);
    f.type[i] = static_cast<int>(pc.type[i]);
    if (m.diameter < 0) f.diameter[i] *= 2.0;
    if (!(f.diameter[i] > 0))
      throw InputError(h.where() + ": atom " + std::to_string(f.id[i]) + ": diameter must be positive");
    if (m.height == ColumnMap::Height::scaled) f.z[i] = zlo + f.z[i] * lz;
  }
  if (m.x_scaled)
    for (std::size_t i = 0; i < n; ++i) f.x[i] = f.header.box.lo[0] + f.x[i] * f.header.box.length(0);
  if (m.y_scaled)
    for (std::size_t i = 0; i < n; ++i) f.y[i] = f.header.box.lo[1] + f.y[i] * f.header.box.length(1);
}

}  // namespace ngf::dump

// Dump reading: formats, multi-file series, and every bad-input case with its message.
#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

#include <filesystem>
#include <fstream>
#include <deque>
#include <sstream>

#include "core/error.hpp"
#include "core/progress.hpp"
#include "dump/reader.hpp"
#include "dump/series.hpp"
#include "io/byte_source.hpp"

namespace fs = std::filesystem;
using namespace ngf::dump;

namespace {
const std::string kCols = "id type diameter mass x y z vx vy vz c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]";

std::string frame_text(long step, int natoms, const std::string& cols = kCols, int rows = -1, bool time = true) {
  std::ostringstream o;
  if (time) o << "ITEM: TIME\n" << step * 1e-5 << "\n";
  o << "ITEM: TIMESTEP\n" << step << "\nITEM: NUMBER OF ATOMS\n" << natoms << "\n";
  o << "ITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.02\nITEM: ATOMS " << cols << "\n";
  if (rows < 0) rows = natoms;
  for (int i = 0; i < rows; ++i)
    o << i + 1 << " 1 0.0008 6.7e-07 0.001 0.002 " << 0.001 * (i + 1) << " 0.1 0 -0.2 -1e-9 -1e-9 -2e-9 0 1e-10 0\n";
  return o.str();
}

fs::path tmpdir() {
  fs::path p = fs::path(NGF_TEST_TMP) / "reader";
  fs::create_directories(p);
  return p;
}

std::string write(const std::string& name, const std::string& bytes) {
  auto p = tmpdir() / name;
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

std::string gzip(const std::string& s) {
  std::string out(compressBound(s.size()) + 64, '\0');
  z_stream z{};
  deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  z.next_in = (Bytef*)s.data();
  z.avail_in = s.size();
  z.next_out = (Bytef*)out.data();
  z.avail_out = out.size();
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

std::string zstd(const std::string& s) {
  std::string out(ZSTD_compressBound(s.size()), '\0');
  out.resize(ZSTD_compress(out.data(), out.size(), s.data(), s.size(), 3));
  return out;
}

std::vector<Frame> read_all(const std::vector<std::string>& paths, ReaderOptions opt = {}) {
  DumpSeries series(paths, opt);
  std::vector<Frame> out;
  RawFrame raw;
  while (series.next(raw)) {
    out.emplace_back();
    parse_frame(raw, opt, out.back());
  }
  return out;
}

std::string error_of(const std::vector<std::string>& paths, ReaderOptions opt = {}) {
  try {
    read_all(paths, opt);
  } catch (const ngf::core::Error& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Reader, PlainGzipZstdGiveTheSameFrames) {
  const std::string text = frame_text(0, 5) + frame_text(100, 5);
  for (const auto& path : {write("a.txt", text), write("a.txt.gz", gzip(text)), write("a.zst", zstd(text))}) {
    auto frames = read_all({path});
    ASSERT_EQ(frames.size(), 2u) << path;
    EXPECT_EQ(frames[1].header.timestep, 100);
    EXPECT_TRUE(frames[1].header.has_time);
    EXPECT_DOUBLE_EQ(frames[1].header.time, 1e-3);
    EXPECT_DOUBLE_EQ(frames[0].z[4], 0.005);
    EXPECT_DOUBLE_EQ(frames[0].stress[2][0], -2e-9);
    EXPECT_DOUBLE_EQ(frames[0].vz[3], -0.2);
    EXPECT_EQ(frames[0].header.box.boundary, "pp pp ff");
  }
}

TEST(Reader, BytesInMemoryGiveTheFramesOfTheFile) {
  const std::string text = frame_text(0, 5) + frame_text(100, 5);
  const auto from_file = read_all({write("m.txt", text)});
  for (const std::string& bytes : {text, gzip(text), zstd(text)}) {
    auto scanner = open_scanner(ngf::io::bytes_source("mem.dump", bytes), ReaderOptions{});
    std::vector<Frame> frames;
    RawFrame raw;
    while (scanner->next(raw)) {
      frames.emplace_back();
      parse_frame(raw, ReaderOptions{}, frames.back());
    }
    ASSERT_EQ(frames.size(), from_file.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(frames[i].header.timestep, from_file[i].header.timestep);
      EXPECT_EQ(frames[i].z, from_file[i].z);
      EXPECT_EQ(frames[i].stress[4], from_file[i].stress[4]);
    }
  }
  auto bad = open_scanner(ngf::io::bytes_source("mem.dump", text.substr(0, text.size() - 30)), ReaderOptions{});
  RawFrame raw;
  EXPECT_TRUE(bad->next(raw));
  try {  // the last row is cut short: the scanner or the parser says where
    Frame f;
    if (bad->next(raw)) parse_frame(raw, ReaderOptions{}, f);
    FAIL();
  } catch (const ngf::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mem.dump:32: expected 16 columns, found 10"), std::string::npos) << e.what();
  }
}

// Frames are handed on in place, in blocks the scanner reuses once no frame holds them: frames held
// while later ones are read (the frame loop's window) keep their own rows, through block changes, a
// frame larger than a block, and a final row without its newline, from a file and through zstd.
TEST(Reader, FramesHeldWhileLaterOnesAreReadKeepTheirRows) {
  auto frame_of = [](long step, int natoms) {
    std::string o = "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n" + std::to_string(natoms) +
                    "\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.02\nITEM: ATOMS " + kCols + "\n";
    const std::string tail = " 0 -0.2 -1e-9 -1e-9 -2e-9 0 1e-10 0\n";
    for (int i = 0; i < natoms; ++i)
      o += std::to_string(i + 1) + " 1 0.0008 6.7e-07 0.001 0.002 0.0" + std::to_string(i + 1) + " " +
           std::to_string(step) + tail;
    return o;
  };
  std::vector<int> sizes;
  for (int k = 0; k < 30; ++k) sizes.push_back(3000 + 7919 * k % 41000);
  sizes.insert(sizes.begin() + 12, 120000);  // ~11 MB: more than a block
  std::string text;
  for (std::size_t k = 0; k < sizes.size(); ++k) text += frame_of(long(k), sizes[k]);
  text.pop_back();  // the last row without its newline
  for (const std::string& path : {write("blocks.txt", text), write("blocks.zst", zstd(text))}) {
    ReaderOptions opt;
    DumpSeries series({path}, opt);
    std::deque<RawFrame> held;
    std::size_t checked = 0;
    auto check_oldest = [&] {
      Frame f;
      parse_frame(held.front(), opt, f);
      const std::size_t k = checked++;
      ASSERT_EQ(f.size(), static_cast<std::size_t>(sizes[k])) << path << " frame " << k;
      EXPECT_EQ(f.header.timestep, long(k));
      EXPECT_EQ(f.vx.front(), double(k));
      EXPECT_EQ(f.vx.back(), double(k)) << path << " frame " << k;
      EXPECT_EQ(f.id.back(), sizes[k]);
      held.pop_front();
    };
    for (;;) {
      RawFrame raw;
      if (!series.next(raw)) break;
      held.push_back(std::move(raw));
      if (held.size() > 10) check_oldest();  // ~20 MB held: frames in two or three blocks
    }
    while (!held.empty()) check_oldest();
    EXPECT_EQ(checked, sizes.size()) << path;
  }
}

TEST(Reader, RadiusScaledHeightsAndNoTrailingNewline) {
  std::string cols = "id type radius zs vx vy vz";
  std::string t = "ITEM: TIMESTEP\n3\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n-1 1\nITEM: ATOMS " +
                  cols + "\n1 1 0.5 0.25 0 0 0\n2 1 0.5 0.75 0 0 0";
  ReaderOptions o;
  o.require_stress = false;
  auto frames = read_all({write("r.txt", t)}, o);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_DOUBLE_EQ(frames[0].diameter[0], 1.0);
  EXPECT_DOUBLE_EQ(frames[0].z[0], -0.5);
  EXPECT_DOUBLE_EQ(frames[0].z[1], 0.5);
  EXPECT_TRUE(frames[0].mass.empty());
}

TEST(Reader, SeriesAcrossFilesSkipsRepeatedRestartFrameAndExpandsPattern) {
  write("s.0.txt", frame_text(0, 3) + frame_text(10, 3));
  write("s.10.txt", frame_text(10, 3) + frame_text(20, 3));
  write("s.2.txt", frame_text(5, 3));  // numeric order puts it second, but 5 < 10: must be refused
  const std::string pat = (tmpdir() / "s.*.txt").string();
  auto files = expand_inputs({pat});
  ASSERT_EQ(files.size(), 3u);
  EXPECT_NE(files[1].find("s.2.txt"), std::string::npos);
  EXPECT_NE(error_of({pat}).find("does not follow timestep 10"), std::string::npos);
  auto frames = read_all({(tmpdir() / "s.0.txt").string(), (tmpdir() / "s.10.txt").string()});
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].header.timestep, 20);
}

struct BadCase {
  const char* name;
  std::string bytes;
  const char* message;
};

TEST(Reader, BadInputNamesFileLineAndWhatWasExpected) {
  const std::string good = frame_text(0, 3);
  std::string nan_row = good;
  nan_row.replace(nan_row.rfind("0.1 0 -0.2"), 3, "nan");
  std::string word = good;
  word.replace(word.rfind("0.1 0 -0.2"), 3, "abc");
  std::string short_row = good.substr(0, good.size() - 3) + "\n";  // last row loses its last column
  const std::vector<BadCase> cases = {
      {"truncated.txt", good.substr(0, good.rfind('\n', good.size() - 2) + 1), "truncated frame at timestep 0: expected 3 atom rows, found 2"},
      {"short.txt", short_row, ":14: expected 16 columns, found 15"},
      {"word.txt", word, ":14: column 8 (vx): 'abc' is not a finite number"},
      {"nan.txt", nan_row, ":14: column 8 (vx): 'nan' is not a finite number"},
      {"count.txt", frame_text(0, 3, kCols, 2) + frame_text(10, 3), "the atom count disagrees with the rows"},
      {"backwards.txt", frame_text(10, 3) + frame_text(0, 3), "timestep 0 does not follow timestep 10"},
      {"nocol.txt", frame_text(0, 3, "id type diameter x y z vx vy c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]"),
       "missing required dump column(s): vz"},
      {"tri.txt", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS xy xz yz pp pp ff\n", "triclinic box"},
      {"huge.txt", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1000000000000\n", "exceeds the limit"},
      {"flat.txt", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n1 1\n",
       "zero or negative extent along z"},
      {"empty.txt", "", "no frames in this file"},
      {"longline.txt", "ITEM: TIMESTEP\n" + std::string(10 << 20, '7') + "\n", "header line longer than"},
      {"corrupt.gz", gzip(good).substr(0, 30) + std::string(40, 'x'), "gzip"},
      {"cut.gz", gzip(good).substr(0, 25), "truncated gzip stream"},
      {"corrupt.zst", zstd(good).substr(0, 12) + std::string(40, 'x'), "zstd"},
  };
  for (const auto& c : cases) {
    const std::string path = write(c.name, c.bytes);
    const std::string err = error_of({path});
    EXPECT_NE(err.find(c.message), std::string::npos) << c.name << ": " << err;
    EXPECT_NE(err.find(path), std::string::npos) << c.name << " does not name the file: " << err;
  }
}

TEST(Reader, BinaryDumpMatchesText) {
  // Build a LAMMPS binary dump (revision 2 layout with column names), as dump custom *.bin writes it.
  std::string b;
  auto put = [&b](const void* p, std::size_t n) { b.append(static_cast<const char*>(p), n); };
  const std::string magic = "DUMPCUSTOM";
  std::int64_t marker = -static_cast<std::int64_t>(magic.size());
  int endian = 1, revision = 2;
  const std::string cols = "id type diameter z vx vy vz";
  for (std::int64_t step : {0, 50}) {
    put(&marker, 8);
    put(magic.data(), magic.size());
    put(&endian, 4);
    put(&revision, 4);
    put(&step, 8);
    std::int64_t natoms = 2;
    put(&natoms, 8);
    int tri = 0;
    put(&tri, 4);
    int bnd[6] = {0, 0, 0, 0, 1, 1};
    put(bnd, sizeof bnd);
    double box[6] = {0, 1, 0, 1, 0, 2};
    put(box, sizeof box);
    int size_one = 7;
    put(&size_one, 4);
    int len = 2;
    put(&len, 4);
    put("si", 2);
    char tflag = 1;
    put(&tflag, 1);
    double t = step * 1e-6;
    put(&t, 8);
    len = static_cast<int>(cols.size());
    put(&len, 4);
    put(cols.data(), cols.size());
    int nchunk = 1;
    put(&nchunk, 4);
    int n = 14;
    put(&n, 4);
    double v[14] = {1, 1, 0.001, 0.5, 0.1, 0, 0, 2, 1, 0.001, 1.5, -0.1, 0, 0};
    put(v, sizeof v);
  }
  ReaderOptions o;
  o.require_stress = false;
  auto frames = read_all({write("b.bin", b)}, o);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].header.timestep, 50);
  EXPECT_DOUBLE_EQ(frames[1].header.time, 5e-5);
  EXPECT_DOUBLE_EQ(frames[0].z[1], 1.5);
  EXPECT_DOUBLE_EQ(frames[0].vx[1], -0.1);
  EXPECT_EQ(frames[0].header.box.boundary, "pp pp ff");
  // truncated binary
  const std::string err = error_of({write("cut.bin", b.substr(0, b.size() - 20))}, o);
  EXPECT_NE(err.find("truncated binary frame"), std::string::npos) << err;
}

// The progress line: fraction of the input, rate and time left; frames and bytes for a pipe.
TEST(Progress, LineSaysFractionRateAndTimeLeft) {
  ngf::core::Progress p;
  p.frames = 1234;
  p.bytes_done = 250'000'000;
  p.bytes_total = 1'000'000'000;
  EXPECT_EQ(ngf::core::progress_line(p, 2.0), "25.0 % of 1.00 GB, 125 MB/s, 6 s left, 1234 frames");
  p.bytes_done = 10'000'000;
  EXPECT_EQ(ngf::core::progress_line(p, 1.0), "1.0 % of 1.00 GB, 10 MB/s, 1 min 39 s left, 1234 frames");
  p.bytes_total = 0;
  EXPECT_EQ(ngf::core::progress_line(p, 1.0), "1234 frames, 10 MB, 10 MB/s");
}

// Work counted in items (ngf-compare's flows): the fraction done and the time left at the rate so far.
TEST(Progress, LineCountsItems) {
  ngf::core::Progress p;
  p.items_total = 20;
  p.unit = "flows";
  EXPECT_EQ(ngf::core::progress_line(p, 1.0), "0.0 % (0 of 20 flows), time left unknown");
  p.items_done = 5;
  EXPECT_EQ(ngf::core::progress_line(p, 2.0), "25.0 % (5 of 20 flows), 6 s left");
}

// A series reports the bytes it has read of its files' total (for the progress line).
TEST(Progress, SeriesCountsBytesOfItsFiles) {
  const std::string dump = std::string(NGF_SAMPLES) + "/planar-V1/dump.planar-V1.txt.zst";
  ngf::dump::ReaderOptions o;
  ngf::dump::DumpSeries s({dump}, o);
  const auto total = s.bytes_total();
  EXPECT_EQ(total, std::filesystem::file_size(dump));
  ngf::dump::RawFrame raw;
  std::uint64_t last = 0;
  int frames = 0;
  while (s.next(raw)) {
    EXPECT_GE(s.bytes_done(), last);
    EXPECT_LE(s.bytes_done(), total);
    last = s.bytes_done();
    ++frames;
  }
  EXPECT_EQ(frames, 31);
  EXPECT_EQ(s.bytes_done(), total);  // the compressed file, read to its end
}

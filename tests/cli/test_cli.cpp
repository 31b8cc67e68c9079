// ngf-bin's command-line behaviour as a table: arguments, expected exit code, expected text on
// stdout/stderr; plus end-to-end physics on the bundled samples and atomic output on failure.
#include <algorithm>
#include <gtest/gtest.h>

#include <cstdlib>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli_util.hpp"


namespace {
RunResult run(const std::string& args, const std::string& stdin_file = "/dev/null") {
  return sh(std::string(NGF_BIN) + " " + args, stdin_file);
}

const std::string samples = NGF_SAMPLES;
std::string sample(const std::string& flow) {
  return "--meta " + samples + "/" + flow + "/meta." + flow + ".txt " + samples + "/" + flow + "/dump." + flow + ".txt.zst";
}

void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// The TSV stream (the shared TSV reading): per layer, the mean of each column over frames.
struct Table {
  std::vector<std::string> names;
  std::map<int, std::vector<double>> mean;  // layer -> column means
  std::map<std::string, std::string> attrs;
};
Table parse(const std::string& text) {
  const Tsv tsv = parse_tsv(text);
  Table t{tsv.names, {}, tsv.meta};
  const int layer_col = tsv.find("layer");
  if (layer_col < 0) throw std::runtime_error("no layer column in the TSV stream");
  std::map<int, int> count;
  for (const auto& row : tsv.rows) {
    const int layer = static_cast<int>(row[static_cast<std::size_t>(layer_col)]);
    auto& m = t.mean[layer];
    m.resize(row.size(), 0.0);
    for (std::size_t i = 0; i < row.size(); ++i) m[i] += row[i];
    ++count[layer];
  }
  for (auto& [k, m] : t.mean)
    for (auto& v : m) v /= count[k];
  return t;
}
int col(const Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (t.names[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}
}  // namespace

struct CliCase {
  std::string name, args;
  int code;
  std::string expect;  // substring of stdout (code 0) or stderr (otherwise)
};

TEST(Cli, Table) {
  const fs::path d = tmp() / "table";
  fs::create_directories(d);
  const std::string good = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.01\n"
                           "ITEM: ATOMS id type diameter z vx vy vz\n1 2 0.001 0.0005 0 0 0\n2 1 0.001 0.003 0.1 0.02 0\n";
  // the same with no grain moving along y in a box 10 d thick: 2-D or 3-D, the data do not tell
  write(d / "planar.txt", good.substr(0, good.size() - 11) + "0.1 0 0\n");
  write(d / "tiny.txt", good);
  write(d / "short.txt", good.substr(0, good.size() - 11) + "0.1 0\n");  // a row cut short
  write(d / "notime.txt", good);
  // walls: type 2 below and above the flow (straddles); 2 bottom / 3 top; five flowing grains
  const std::string head = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n7\nITEM: BOX BOUNDS pp pp ff\n0 0.01\n0 0.01\n0 0.02\n"
                           "ITEM: ATOMS id type diameter z vx vy vz\n";
  const std::string flow5 = "3 1 0.001 0.003 0 0 0\n4 1 0.001 0.004 0 0 0\n5 1 0.001 0.005 0 0 0\n"
                            "6 1 0.001 0.006 0 0 0\n7 1 0.001 0.007 0 0 0\n";
  write(d / "straddle.txt", head + "1 2 0.001 0.0005 0 0 0\n2 2 0.001 0.0095 0 0 0\n" + flow5);
  write(d / "twowalls.txt", head + "1 2 0.001 0.0005 0 0 0\n2 3 0.001 0.0095 0 0 0\n" + flow5);
  const std::vector<CliCase> cases = {
      {"help", "--help", 0, "Bin LAMMPS dump frames"},
      {"version", "--version", 0, "ngf-bin 0.1.0"},
      {"no input", "", 2, "ngf-bin: dumps is required"},
      {"unknown option", "--frobnicate x", 2, "ngf-bin: The following argument was not expected"},
      {"missing file", (d / "nope.txt").string(), 1, "ngf-bin: " + (d / "nope.txt").string() + ": cannot open"},
      {"bad weighting", "--weight disk --no-stress --dt 1 " + (d / "tiny.txt").string(), 2, "--weight: 'disk' is not one of cross-section, slab"},
      {"bad axis", "--axis w --no-stress --dt 1 " + (d / "tiny.txt").string(), 2, "--axis: 'w' is not one of x, y, z"},
      {"axis is a name, not a number", "--axis 2 --no-stress --dt 1 " + (d / "tiny.txt").string(), 2, "--axis: '2' is not one of"},
      {"no time", "--no-stress --wall-types 2 " + (d / "notime.txt").string(), 1, "no ITEM: TIME and no time step is known; give --dt or --meta"},
      {"short row", "--no-stress --dt 1 --wall-types 2 " + (d / "short.txt").string(), 1,
       (d / "short.txt").string() + ":11: expected 7 columns, found 6"},
      {"no stress columns", "--dt 1 --wall-types 2 " + (d / "tiny.txt").string(), 1, "missing required dump column(s): per-atom stress c_*[1..6]; name them with --stress-columns, or use --no-stress"},
      {"no walls", "--no-stress --dt 1 " + (d / "tiny.txt").string(), 1, "no bottom-wall grains in this frame (the wall types are not known, or wrong); set the wall types with --wall-types"},
      {"tiny ok", "--no-stress --dt 1 --wall-types 2 " + (d / "tiny.txt").string(), 0, "# ngf-bin 0.1.0\n# command: "},
      {"bad list", "--wall-types 2,x " + (d / "tiny.txt").string(), 2, "--wall-types: expected a list of integers"},
      {"2-D or 3-D not told", "--no-stress --dt 1 --wall-types 2 " + (d / "planar.txt").string(), 1,
       "no grain moves along y (the box 0.01 thick there) while they move along x: a 2-D run (LAMMPS dimension 2) or a "
       "3-D one, which the data do not tell; give --dimension 2 or 3"},
      {"told 3-D", "--dimension 3 --no-stress --dt 1 --wall-types 2 " + (d / "planar.txt").string(), 0, "# flow_types"},
      {"told 2-D", "--dimension 2 --rho-s 1 --no-stress --dt 1 --wall-types 2 " + (d / "planar.txt").string(), 0,
       "# dimension = 2\n"},
      {"bad dimension", "--dimension 4 --no-stress --dt 1 " + (d / "tiny.txt").string(), 2, "--dimension: '4' is not one of 2, 3"},
      {"bad units", "--units metal --no-stress --dt 1 " + (d / "tiny.txt").string(), 2, "--units: 'metal' is not one of si, lj"},
      {"negative frame", "--frames -5: --no-stress --dt 1 " + (d / "tiny.txt").string(), 2,
       "--frames: expected FIRST:LAST[:STRIDE], integers >= 0"},
      {"bad timesteps", "--timesteps 10 --no-stress --dt 1 " + (d / "tiny.txt").string(), 2, "--timesteps: expected T0:T1"},
      {"selection leaves nothing", "--timesteps 999999: --no-stress --dt 1 --wall-types 2 " + (d / "tiny.txt").string(), 1,
       "the selection leaves no frame of the input"},
      {"wall type straddles", "--no-stress --dt 1 --wall-types 2 " + (d / "straddle.txt").string(), 1,
       "wall type 2 straddles the flowing packing (1 grains below its centre of mass"},
      {"walls swapped", "--no-stress --dt 1 --bottom-wall-types 3 --top-wall-types 2 " + (d / "twowalls.txt").string(), 1,
       "bottom-wall type 3 lies above the flowing grains' centre of mass at z = 0.005 m: the walls are swapped"},
      {"walls found by height", "--no-stress --dt 1 --wall-types 3,2 " + (d / "twowalls.txt").string(), 0,
       "# bottom_wall_types = 2\n"},
      {"flow outside flat walls", "--no-stress --dt 1 --walls 0,0.002 " + (d / "twowalls.txt").string(), 1,
       (d / "twowalls.txt").string() + ":1: 5 of 7 flowing grains lie more than a diameter outside the walls"},
      {"flat walls", "--no-stress --dt 1 --walls 0.001,0.009 --flow-types 1 " + (d / "twowalls.txt").string(), 0,
       "# flat_walls_m = 0.001 0.009\n"},
      {"flat walls need two heights", "--no-stress --dt 1 --walls 0.001 " + (d / "twowalls.txt").string(), 2,
       "--walls"},
      {"flat walls exclude wall types", "--no-stress --dt 1 --walls 0,0.01 --wall-types 2 " + (d / "twowalls.txt").string(),
       2, "--wall-types excludes --walls"},
  };
  for (const auto& c : cases) {
    RunResult r = run(c.args);
    EXPECT_EQ(r.code, c.code) << c.name << "\nstderr: " << r.err;
    const std::string& text = c.code == 0 ? r.out : r.err;
    EXPECT_NE(text.find(c.expect), std::string::npos) << c.name << ": got\n" << text.substr(0, 400);
    if (c.code != 0) {
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": error is not one line: " << r.err;
    }
  }
}

// The new user's case (issue 16): a deck whose box is twice as tall as the packing puts the top wall
// below the box's mid-plane; --wall-types must still find it, and give the layer data --meta gives.
TEST(Cli, WallTypesFoundFromTheDataNotTheBox) {
  const std::string meta = samples + "/planar-V1/meta.planar-V1.txt";
  const std::string dump = samples + "/planar-V1/dump.planar-V1.txt.zst";
  const fs::path tall = tmp() / "tall.txt";
  // the box's z bound doubled in every frame
  sh("zstd -dc " + dump + " | awk '/^ITEM: BOX BOUNDS/ {print; getline; print; getline; print; getline; "
     "print $1, 2 * $2; next} {print}' > " + tall.string());
  RunResult a = run("--meta " + meta + " --layers 60 " + dump + " -o -");
  RunResult b = run("--meta " + meta + " --wall-types 2,3 --layers 60 " + tall.string() + " -o -");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  Table ta = parse(a.out), tb = parse(b.out);
  const int top = col(ta, "wall_top_z");
  EXPECT_LT(tb.mean.at(0)[top], 0.018) << "the top wall must be found at its grains, not at the box top";
  EXPECT_NEAR(tb.mean.at(0)[top], ta.mean.at(0)[top], 1e-15);
  auto body = [](const std::string& s) { return s.substr(s.find("\n#frame")); };
  EXPECT_EQ(body(a.out), body(b.out)) << "layer data differ from the run with --meta";
}

// --axis (issue 16): the gravity sample with its z axis swapped with y (or x) in every column, the box
// and the six stress components, binned with --axis y (x), gives the same profile and equilibrium check,
// to the last digit, through ngf-bin | ngf-average.
TEST(Cli, AxisExchangeGivesTheSameProfile) {
  const std::string dir = samples + "/gravity-P1-V1/";
  const std::string meta = dir + "meta.gravity-P1-V1.txt", dump = dir + "dump.gravity-P1-V1.txt.zst";
  const std::string average = NGF_AVERAGE;
  auto sh_out = [](const std::string& cmd) {
    RunResult r = sh(cmd);
    EXPECT_EQ(r.code, 0) << cmd << "\n" << r.err;
    return r.out;
  };
  RunResult ref = run("--meta " + meta + " " + dump + " -o " + (tmp() / "axis-z.h5").string());
  ASSERT_EQ(ref.code, 0) << ref.err;
  const std::string zp = sh_out(average + " -q --check-equilibrium --min-strain 1 " + (tmp() / "axis-z.h5").string() + " -o -");
  struct Swap {
    const char* axis;
    int a, b;                  // the dump's axes swapped with z (0-based: x 0, y 1, z 2)
    const char* cols;          // awk swaps of the atom columns: position, velocity, stress
    const char* bounds;
    const char* gravity;
  };
  const Swap swaps[] = {
      {"y", 1, 2, "t = $6; $6 = $7; $7 = t; t = $9; $9 = $10; $10 = t; t = $12; $12 = $13; $13 = t; t = $14; $14 = $15; $15 = t;",
       "pp ff pp", "0 -5.968310366 0"},
      {"x", 0, 2, "t = $5; $5 = $7; $7 = t; t = $8; $8 = $10; $10 = t; t = $11; $11 = $13; $13 = t; t = $14; $14 = $16; $16 = t;",
       "ff pp pp", "-5.968310366 0 0"},
  };
  for (const auto& w : swaps) {
    const fs::path sd = tmp() / (std::string("axis-") + w.axis + ".txt"), sm = tmp() / (std::string("axis-") + w.axis + ".meta");
    // box lines: the three bounds after BOX BOUNDS, a and b exchanged
    sh("zstd -dc " + dump + " | awk -v a=" + std::to_string(w.a + 1) + " -v b=" + std::to_string(w.b + 1) +
       " '/^ITEM: BOX BOUNDS/ {print \"ITEM: BOX BOUNDS " + w.bounds + "\"; for (i = 1; i <= 3; i++) {getline; l[i] = $0};"
       " t = l[a]; l[a] = l[b]; l[b] = t; for (i = 1; i <= 3; i++) print l[i]; next}"
       " /^ITEM: ATOMS/ {atoms = 1; print; next} /^ITEM:/ {atoms = 0} atoms {" + w.cols + " print; next} {print}' > " + sd.string());
    sh("sed 's/^gravity_m_per_s2 = .*/gravity_m_per_s2 = " + std::string(w.gravity) + "/' " + meta + " > " + sm.string());
    const fs::path h5 = tmp() / (std::string("axis-") + w.axis + ".h5");
    RunResult r = run(std::string("--axis ") + w.axis + " --meta " + sm.string() + " " + sd.string() + " -o " + h5.string());
    ASSERT_EQ(r.code, 0) << w.axis << ": " << r.err;
    const std::string p = sh_out(average + " -q --check-equilibrium --min-strain 1 " + h5.string() + " -o -");
    auto body = [](const std::string& t) { return t.substr(t.find("\n#layer")); };
    EXPECT_EQ(body(p), body(zp)) << "--axis " << w.axis << ": the profile differs from the unswapped dump's";
    EXPECT_NE(p.find("# gradient_axis = " + std::string(w.axis) + "\n"), std::string::npos);
    EXPECT_NE(p.find("# gravity_m_per_s2 = 0 0 -5.968310366\n"), std::string::npos) << "gravity not in the layers' frame";
  }
}

TEST(Cli, StdinMatchesFileAndThreadsAgree) {
  const std::string meta = samples + "/planar-V1/meta.planar-V1.txt";
  const std::string dump = samples + "/planar-V1/dump.planar-V1.txt.zst";
  RunResult a = run("--meta " + meta + " -j 1 " + dump + " -o -");
  RunResult b = run("--meta " + meta + " -j 2 - -o -", dump);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  auto strip = [](const std::string& s) { return s.substr(s.find('\n', s.find("# command:")) + 1); };
  EXPECT_EQ(strip(a.out), strip(b.out)) << "output depends on threads or on reading from stdin";
}

TEST(Cli, SplitDumpGivesTheSameOutput) {
  // the sample's frames split over two files (a restarted run, the boundary frame repeated): the layer
  // data are identical, bit for bit, to those of the single file
  const std::string meta = samples + "/planar-V1/meta.planar-V1.txt";
  const std::string dump = samples + "/planar-V1/dump.planar-V1.txt.zst";
  const fs::path a = tmp() / "split.1.txt", b = tmp() / "split.2.txt";
  // frames 0..15 in the first file, 15..30 in the second (frame 15 repeated, as LAMMPS writes on
  // restart); with dump_modify time yes each frame starts with ITEM: TIME
  sh("zstd -dc " + dump + " | awk '/^ITEM: TIME$/ {n++} n <= 16' > " + a.string());
  sh("zstd -dc " + dump + " | awk '/^ITEM: TIME$/ {n++} n >= 16' > " + b.string());
  RunResult whole = run("--meta " + meta + " " + dump + " -o -");
  RunResult parts = run("--meta " + meta + " " + a.string() + " " + b.string() + " -o -");
  ASSERT_EQ(whole.code, 0) << whole.err;
  ASSERT_EQ(parts.code, 0) << parts.err;
  auto strip = [](const std::string& s) { return s.substr(s.find('\n', s.find("# command:")) + 1); };
  EXPECT_EQ(strip(whole.out), strip(parts.out));
}

TEST(Cli, KilledRunLeavesNoOutput) {
  // a run killed halfway (SIGTERM while it reads a slow stdin, once its temporary file exists: polled,
  // not a fixed wait) leaves neither the output nor its temporary file
  const fs::path out = tmp() / "killed.h5";
  fs::remove(out);
  const std::string dump = samples + "/planar-V1/dump.planar-V1.txt.zst";
  const std::string cmd = "{ zstd -dc " + dump + "; sleep 3; zstd -dc " + dump + "; } | " + std::string(NGF_BIN) +
                          " --meta " + samples + "/planar-V1/meta.planar-V1.txt - -o " + out.string() +
                          " & pid=$!; for i in $(seq 200); do ls " + tmp().string() + " | grep -q 'killed.h5.tmp' && break; sleep 0.05; done; ls " +
                          tmp().string() + " | grep -c 'killed.h5.tmp'; kill -TERM $pid; wait $pid; echo rc=$?";
  RunResult r = sh(cmd);
  EXPECT_NE(r.out.find("1\n"), std::string::npos) << "no temporary file while running: " << r.out;
  EXPECT_NE(r.out.find("rc=143"), std::string::npos) << r.out << r.err;  // died of SIGTERM
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(tmp()))
    EXPECT_EQ(e.path().string().find("killed.h5.tmp"), std::string::npos) << "left behind: " << e.path();
}

TEST(Cli, FailedRunLeavesNoOutputFile) {
  const fs::path out = tmp() / "fail.h5";
  fs::remove(out);
  const fs::path bad = tmp() / "bad.txt";
  const std::string dump = slurp(samples + "/planar-V1/dump.planar-V1.txt.zst");
  write(bad, dump.substr(0, dump.size() / 2));  // a half-copied transfer
  RunResult r = run("--meta " + samples + "/planar-V1/meta.planar-V1.txt " + bad.string() + " -o " + out.string());
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("truncated zstd stream"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(tmp()))
    EXPECT_EQ(e.path().string().find("fail.h5.tmp"), std::string::npos) << "left behind: " << e.path();
}

// The HDF5 file holds the same numbers as the TSV stream, with the documented shapes and attributes.
TEST(Cli, Hdf5MatchesTsv) {
  const fs::path out = tmp() / "planar.h5";
  fs::remove(out);
  RunResult r = run(sample("planar-V1") + " -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  RunResult t = run(sample("planar-V1") + " -o -");
  ASSERT_EQ(t.code, 0) << t.err;
  Table tsv = parse(t.out);

  hid_t f = H5Fopen(out.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  hid_t ds = H5Dopen2(f, "/layers/packing_fraction", H5P_DEFAULT);
  ASSERT_GE(ds, 0);
  hid_t sp = H5Dget_space(ds);
  hsize_t dims[2] = {0, 0};
  ASSERT_EQ(H5Sget_simple_extent_ndims(sp), 2);
  H5Sget_simple_extent_dims(sp, dims, nullptr);
  EXPECT_EQ(dims[1], tsv.mean.size());
  std::vector<double> phi(dims[0] * dims[1]);
  H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, phi.data());
  H5Sclose(sp);
  H5Dclose(ds);
  double n_layers = 0;
  hid_t at = H5Aopen(f, "n_layers", H5P_DEFAULT);
  ASSERT_GE(at, 0);
  H5Aread(at, H5T_NATIVE_DOUBLE, &n_layers);
  H5Aclose(at);
  H5Fclose(f);
  EXPECT_EQ(static_cast<hsize_t>(n_layers), dims[1]);
  EXPECT_EQ(dims[0], 31u);  // frames in the sample (30 intervals)
  const int c = col(tsv, "packing_fraction");
  for (hsize_t k = 0; k < dims[1]; ++k) {
    double mean = 0;
    for (hsize_t i = 0; i < dims[0]; ++i) mean += phi[i * dims[1] + k] / dims[0];
    // TSV numbers are shortest round-trip text, so the two agree to rounding of the mean
    EXPECT_NEAR(mean, tsv.mean.at(static_cast<int>(k))[c], 1e-14) << "layer " << k;
  }
}

// End to end on the bundled ci-scale dumps: physical packing fraction and the stress the wall imposes.
TEST(Cli, SamplesArePhysical) {
  for (const std::string flow : {"planar-V1", "gravity-P1-V1", "chute-fv-60"}) {
    RunResult r = run(sample(flow) + " -o -");
    ASSERT_EQ(r.code, 0) << flow << ": " << r.err;
    Table t = parse(r.out);
    const int z = col(t, "z"), phi = col(t, "packing_fraction"), top = col(t, "wall_top_z"),
              bot = col(t, "wall_bottom_z");
    const double d = std::stod(t.attrs.at("d_m"));
    double sum = 0;
    int n = 0;
    for (const auto& [k, m] : t.mean) {
      const double gap = m[top] - m[bot];
      if (m[z] > 4 * d && m[z] < gap - 4 * d) {  // the paper's 4 d wall exclusion
        EXPECT_GT(m[phi], 0.45) << flow << " layer " << k;
        EXPECT_LT(m[phi], 0.68) << flow << " layer " << k;
        sum += m[phi];
        ++n;
      }
    }
    ASSERT_GT(n, 4) << flow;
    EXPECT_GT(sum / n, 0.5) << flow;
    EXPECT_LT(sum / n, 0.65) << flow;
  }
}

// An output path that is a symbolic link: the file it names gets the output and the link stays a link
// (-o /dev/stdout with stdout a file once replaced /dev/stdout itself with a regular file, as root). The
// /dev/stdout case is rebuilt in the test's own directory, a link to /proc/self/fd/1, so that a
// regression replaces that link and not the machine's /dev/stdout.
TEST(Cli, OutputThroughASymlinkKeepsTheLink) {
  const std::string dump = samples + "/planar-V1/dump.planar-V1.txt.zst", meta = samples + "/planar-V1/meta.planar-V1.txt";
  const fs::path real = tmp() / "link-target.tsv", link = tmp() / "link.tsv", captured = tmp() / "captured.tsv";
  fs::remove(real);
  fs::remove(link);
  fs::create_symlink(real, link);
  auto r = sh(std::string(NGF_BIN) + " -q --meta " + meta + " " + dump + " -o " + link.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_GT(fs::file_size(real), 1000u);
  const fs::path out = tmp() / "stdout-link";
  fs::remove(out);
  fs::create_symlink("/proc/self/fd/1", out);
  r = sh(std::string(NGF_BIN) + " -q --meta " + meta + " " + dump + " -o " + out.string() + " > " + captured.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(out)) << "the link to /proc/self/fd/1 was replaced";
  auto data = [](const std::string& text) {  // the rows, without the header lines (the command differs)
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
      if (!line.empty() && line[0] != '#') out += line + "\n";
    return out;
  };
  EXPECT_GT(data(slurp(captured)).size(), 1000u);
  EXPECT_EQ(data(slurp(captured)), data(slurp(real)));
}

// Every number option of every tool reads its argument by the one number rule (core::number.hpp): the
// whole argument, decimal, finite, of the option's sign; CLI11's own conversion took nan, inf and hex
// (ngf-bin --rho-s nan ran to the end and wrote NaN stresses). The options are found from --help, so a
// new one is tested without being listed here.
TEST(Cli, EveryNumberOptionTakesTheOneNumberRule) {
  const std::vector<std::string> tools = {NGF_BIN, NGF_AVERAGE, NGF_FIT, NGF_PDE, NGF_COMPARE, NGF_ACCURACY, NGF_HSTOP};
  std::size_t options = 0;
  for (const auto& tool : tools) {
    const auto help = sh(tool + " --help");
    ASSERT_EQ(help.code, 0) << tool;
    std::istringstream in(help.out);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string names, type;
      ls >> names >> type;
      if (names.rfind("-", 0) != 0) continue;
      const std::string opt = names.substr(names.rfind(',') == std::string::npos ? 0 : names.rfind(',') + 1);
      const bool is_float = type.rfind("FLOAT", 0) == 0, is_int = type.rfind("INT", 0) == 0;
      if (!(is_float || is_int) || line.find("value in") != std::string::npos) continue;  // a named choice
      ++options;
      const bool positive = type.find(":POSITIVE") != std::string::npos,
                 nonnegative = type.find(":NONNEGATIVE") != std::string::npos;
      std::vector<std::string> refused = {"nan", "inf", "-inf", "0x10", "'1 '", "''", "1,2", "abc"};
      if (is_float) refused.push_back("1e400");
      if (is_int) refused.push_back("1.5");
      if (positive) refused.push_back("0");
      if (positive || nonnegative) refused.push_back("-1");
      for (const auto& v : refused) {
        const auto r = sh(tool + " " + opt + " " + v + " no-such-input");
        EXPECT_EQ(r.code, 2) << tool << " " << opt << " " << v << ": " << r.err;
        EXPECT_NE(r.err.find(opt + ": expected a"), std::string::npos) << tool << " " << opt << " " << v << ": " << r.err;
      }
      // a good value gets past the options (to the missing input)
      const auto r = sh(tool + " " + opt + " 1 no-such-input");
      EXPECT_EQ(r.err.find(opt + ": expected"), std::string::npos) << tool << " " << opt << ": " << r.err;
    }
  }
  EXPECT_GE(options, 27u);  // 27 when written
}

// Out of space (issue 34): the layer data onto a 100 KB filesystem (a tmpfs in a mount namespace of the
// test's own: unshare -m as root, -rm otherwise) end in one line naming the file and the operating
// system's reason, exit 1, no HDF5 diagnostics, no crash (before: HDF5's error stack, then SIGSEGV in
// HDF5's exit handler), and nothing left on the filesystem; with one thread and two.
TEST(Cli, OutOfSpaceIsOneLineAndNoCrash) {
  const fs::path mnt = tmp() / "small-fs";
  fs::create_directories(mnt);
  const std::string ns = ::geteuid() == 0 ? "unshare -m" : "unshare -rm";
  if (sh(ns + " sh -c 'mount -t tmpfs -o size=100k tmpfs " + mnt.string() + "'").code != 0) {
    // in CI a skip would pass a set-up that tests nothing: it fails there
    if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true")
      FAIL() << "CI=true: no mount namespace here (neither root nor user namespaces), and CI may not skip";
    GTEST_SKIP() << "no mount namespace here (neither root nor user namespaces): the test cannot make its filesystem";
  }
  for (const char* threads : {"1", "2"}) {
    const auto r = sh(ns + " sh -c 'mount -t tmpfs -o size=100k tmpfs " + mnt.string() + " && { " + std::string(NGF_BIN) +
                      " -j " + threads + " " + sample("planar-V1") + " -o " + mnt.string() + "/out.h5; rc=$?; ls -A " +
                      mnt.string() + "; exit $rc; }'");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(r.err, "ngf-bin: " + mnt.string() + "/out.h5: HDF5: write failed (No space left on device)\n") << threads;
    EXPECT_EQ(r.out, "") << "left on the filesystem: " << r.out;
  }
}

// What a user gives against what the dump carries (issue 48): the planar-V1 sample has diameter and mass
// columns (masses over volumes: 2500 kg/m^3, mean flowing diameter ~8e-4 m) and ITEM: TIME (its frames'
// spacing over their timesteps is the run's dt). A contradicted value is refused in one line, with how to
// resolve it; trusted, or agreeing, it is recorded in the output's metadata. An lj dump without ITEM:
// UNITS read as SI is refused: its masses give a density of no solid in kg/m^3.
TEST(Cli, OptionsTheDumpContradicts) {
  const std::string dump = samples + "/planar-V1/dump.planar-V1.txt.zst";
  const std::string meta = " --meta " + samples + "/planar-V1/meta.planar-V1.txt ";
  const fs::path d = tmp() / "contradicts";
  fs::create_directories(d);
  // lj numbers (diameter 1, mass pi/6: density 1) with no ITEM: UNITS, walls of type 2 below and above
  const std::string lj = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS pp pp ff\n0 10\n0 10\n0 10\n"
                         "ITEM: ATOMS id type diameter mass z vx vy vz\n1 2 1 0.5235987756 0.5 0 0 0\n"
                         "2 1 1 0.5235987756 3 0.1 0.02 0\n3 1 1 0.5235987756 5 0.2 0.01 0\n4 3 1 0.5235987756 9.5 0 0 0\n";
  write(d / "lj.txt", lj);
  struct Case {
    std::string name, args;
    int code;
    std::string expect;  // in stdout (code 0) or stderr
  };
  const std::vector<Case> cases = {
      {"density given, contradicted", meta + "--rho-s 1000 " + dump, 2,
       "the solid density given, 1000, contradicts the grains' masses over their volumes, 2500; drop --rho-s (the masses give "
       "it), or give --trust rho-s if the dump's masses are not the grains' own"},
      {"density given, trusted", meta + "--rho-s 1000 --trust rho-s " + dump, 0,
       "# rho_s_source = given (1000; trusted over the grains' masses over their volumes, 2500)\n"},
      {"density from the metadata, agreeing", meta + dump, 0,
       "# rho_s_source = the metadata's (2500; agrees with the grains' masses over their volumes, 2500)\n"},
      {"density by default, agreeing", "--dt 1e-6 --trust dt --wall-types 2,3 --no-stress " + dump, 0,
       "# rho_s_source = the SI default (2500; agrees with the grains' masses over their volumes, 2500)\n"},
      {"diameter given, contradicted", meta + "--d 2e-3 " + dump, 2,
       "the grain diameter d given, 0.002, contradicts the flowing grains' mean diameter, 0.000"},
      {"diameter given, trusted", meta + "--d 2e-3 --trust d " + dump, 0, "# d_source = given (0.002; trusted over"},
      {"diameter from the metadata, agreeing", meta + dump, 0, "# d_source = the metadata's (0.0008; agrees with the flowing grains' mean diameter"},
      {"time step given, contradicted", meta + "--dt 1e-9 " + dump, 2,
       "the time step given, 1e-09, contradicts ITEM: TIME's spacing over the first two frames, 5.17767e-06; drop --dt"},
      {"time step given, trusted", meta + "--dt 1e-9 --trust dt " + dump, 0,
       "# dt_source = ITEM: TIME (the frames' own times; given dt 1e-09 trusted where the frames' spacing differs)\n"},
      {"time step from the metadata", meta + dump, 0,
       "# dt_source = ITEM: TIME (the frames' own times; the metadata's dt 5.17767e-06 agrees with the frames' spacing"},
      {"lj dump read as SI", "--no-stress --dt 1 --wall-types 2,3 " + (d / "lj.txt").string(), 1,
       "the grains' masses over their volumes give a solid density of 1, no solid's in kg/m^3: SI is assumed (the dump has no "
       "ITEM: UNITS), are these lj units?; give --units lj, or --units si if the numbers are SI"},
      {"lj dump read as lj", "--units lj --no-stress --dt 1 --wall-types 2,3 " + (d / "lj.txt").string(), 0,
       "# rho_s_source = the grains' masses over their volumes (1)\n"},
      {"lj numbers said to be SI", "--units si --no-stress --dt 1 --wall-types 2,3 " + (d / "lj.txt").string(), 0,
       "# rho_s_source = the grains' masses over their volumes (1; the SI default 2500 contradicted)\n"},
      {"a trust list's word", "--trust mass " + dump, 2, "--trust: 'mass' is not one of rho-s, d, dt"},
  };
  for (const auto& c : cases) {
    const RunResult r = run(c.args + " --frames 0:3 -o -");  // (three frames: the time step's check takes two)
    EXPECT_EQ(r.code, c.code) << c.name << "\nstderr: " << r.err.substr(0, 400);
    const std::string& text = c.code == 0 ? r.out : r.err;
    EXPECT_NE(text.find(c.expect), std::string::npos) << c.name << ": got\n" << text.substr(0, 1200);
    if (c.code != 0) EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": not one line: " << r.err;
  }
}

// cylindrical shells (issue 45): an annulus of grains between a ring of inner-wall and one of outer-wall grains,
// turning rigidly at 2 rad/s about (0.02, 0.02): every shell's angular velocity is 2, its temperature about the
// local mean flow 0, the shells' radii from the inner wall's face; ngf-average makes their radial profile (r,
// the angular velocity, the torque balance), ngf-pde-solve solves across it in r and ngf-fit refuses it in one line
TEST(Cli, CylindricalShellsOfARigidRotation) {
  const fs::path d = tmp() / "shells";
  fs::remove_all(d);
  fs::create_directories(d);
  const double c = 0.02, omega = 2, g = 0.001;
  auto core_number = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  std::string rows;
  int n = 0;
  // an isotropic 100 Pa on every grain (stress times volume, as LAMMPS's stress/atom)
  const std::string p = core_number(-100 * 3.141592653589793 / 6 * g * g * g), stress = p + " " + p + " " + p + " 0 0 0";
  auto add = [&](int type, double x, double y, double z) {
    rows += std::to_string(++n) + " " + std::to_string(type) + " " + core_number(g) + " " + core_number(x) + " " + core_number(y) + " " +
            core_number(z) + " " + core_number(-omega * (y - c)) + " " + core_number(omega * (x - c)) + " 0 " + stress + "\n";
  };
  for (int k = 0; k < 48; ++k)
    for (double z : {0.0005, 0.0015}) {
      const double t = 2 * 3.141592653589793 * k / 48;
      add(2, c + 0.004 * std::cos(t), c + 0.004 * std::sin(t), z);
      add(3, c + 0.016 * std::cos(t), c + 0.016 * std::sin(t), z);
    }
  for (double x = c - 0.015; x <= c + 0.015; x += 0.00105)
    for (double y = c - 0.015; y <= c + 0.015; y += 0.00105) {
      const double r = std::hypot(x - c, y - c);
      if (r > 0.0055 && r < 0.0145)
        for (double z : {0.0005, 0.0015}) add(1, x, y, z);
    }
  std::string frames;
  for (int k = 0; k < 4; ++k)
    frames += "ITEM: TIMESTEP\n" + std::to_string(100 * k) + "\nITEM: TIME\n" + std::to_string(0.01 * k) + "\nITEM: NUMBER OF ATOMS\n" +
              std::to_string(n) + "\nITEM: BOX BOUNDS ff ff pp\n0 0.04\n0 0.04\n0 0.002\n"
              "ITEM: ATOMS id type diameter x y z vx vy vz c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6]\n" + rows;
  write(d / "annulus.txt", frames);
  const std::string in = (d / "annulus.txt").string(), out = (d / "shells.tsv").string();
  const RunResult r = run("-q --cylinder 0.02,0.02 --wall-types 2,3 --layer-width 1 " + in + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream f(out);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("# geometry = cylindrical shells\n"), std::string::npos);
  EXPECT_NE(text.find("\tangular_velocity[1/s]\t"), std::string::npos);
  EXPECT_NE(text.find("\tstress_kinetic_rt[Pa]\t"), std::string::npos);
  const Tsv t = parse_tsv(text);
  const auto omega_col = t.column("angular_velocity"), rad = t.column("r"), temp = t.column("granular_temperature"),
             phi = t.column("packing_fraction");
  ASSERT_GE(t.rows.size(), 9u);
  // the inner wall's face: its ring at 4 mm, grains of 0.5 mm radius: the first shell's centre half a d beyond
  EXPECT_NEAR(rad[0], 0.0045 + 0.0005, 1e-6);
  for (std::size_t k = 1; k + 1 < t.rows.size(); ++k) {
    if (!(phi[k] > 0.2)) continue;
    EXPECT_NEAR(omega_col[k], omega, 1e-9) << k;
    EXPECT_NEAR(temp[k], 0, 1e-18) << k;
  }
  const RunResult h5 = run("-q --cylinder 0.02,0.02 --wall-types 2,3 " + in + " -o " + (d / "shells.h5").string());
  ASSERT_EQ(h5.code, 0) << h5.err;
  for (const std::string& file : {out, (d / "shells.h5").string()}) {
    const RunResult a = sh(std::string(NGF_AVERAGE) + " -q --min-strain 0 --wall-exclusion 1 " + file + " -o " + (d / "p.tsv").string());
    ASSERT_EQ(a.code, 0) << file << ": " << a.err;
    std::ifstream pf(d / "p.tsv");
    const std::string ptext((std::istreambuf_iterator<char>(pf)), std::istreambuf_iterator<char>());
    EXPECT_NE(ptext.find("# geometry = cylindrical shells\n"), std::string::npos);
    const Tsv prof = parse_tsv(ptext);
    const auto w = prof.column("angular_velocity"), rp = prof.column("r"), P = prof.column("pressure");
    ASSERT_GE(w.size(), 5u) << ptext.substr(0, 2000);
    for (std::size_t k = 2; k + 2 < w.size(); ++k) {
      EXPECT_NEAR(w[k], omega, 1e-9) << k;
      EXPECT_GT(rp[k], 0.005);
      EXPECT_LT(rp[k], 0.015);
    }
    // the PDE takes the shells (tests/unit/test_pde_profiles.cpp, ShellsAreSolvedInR, solves some): this rigid
    // rotation's g at the ends is 0 or round-off, so it is solved across r (the output names its columns for
    // shells) or a Dirichlet end refuses it in one line, never the planar refusal; the calibration refuses shells
    const RunResult q = sh(std::string(NGF_PDE) + " -q " + (d / "p.tsv").string() + " -o " + (d / "pde.tsv").string());
    EXPECT_EQ(q.err.find("planar only"), std::string::npos) << q.err;
    if (q.code == 0) {
      std::ifstream qf(d / "pde.tsv");
      const std::string qtext((std::istreambuf_iterator<char>(qf)), std::istreambuf_iterator<char>());
      EXPECT_NE(qtext.find("# geometry = cylindrical shells\n"), std::string::npos);
      EXPECT_NE(qtext.find("\tangular_velocity_pde[1/s]\t"), std::string::npos);
      fs::remove(d / "pde.tsv");
    } else {
      EXPECT_NE(q.err.find("a Dirichlet boundary value must be a fluidity > 0"), std::string::npos) << q.err;
      EXPECT_FALSE(fs::exists(d / "pde.tsv"));
    }
    const RunResult fit = sh(std::string(NGF_FIT) + " -q " + (d / "p.tsv").string() + " -o " + (d / "fit.tsv").string());
    EXPECT_EQ(fit.code, 1);
    EXPECT_NE(fit.err.find("a profile of cylindrical shells: the calibration on the planar families is planar only"), std::string::npos) << fit.err;
    EXPECT_FALSE(fs::exists(d / "fit.tsv"));
  }
  // the axis outside the box
  const RunResult o = run("-q --cylinder 0.5,0.02 --wall-types 2,3 " + in + " -o " + (d / "x.tsv").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("the cylinder's axis (0.5, 0.02) lies outside the box"), std::string::npos) << o.err;
  // the axis from the metadata (in.annulus writes it): the same shells as asked; an axis asked elsewhere, a
  // planar scene's metadata with an axis asked, and cylindrical metadata without an axis are refused
  struct MetaCase {
    std::string meta, args, error;
    int code;
  };
  const std::vector<MetaCase> cases{
      {"geometry = cylindrical shells\naxis_x_m = 0.02\naxis_y_m = 0.02\n", "", "", 0},
      {"geometry = cylindrical shells\naxis_x_m = 0.02\naxis_y_m = 0.02\n", "--cylinder 0.02,0.02 ", "", 0},
      {"geometry = cylindrical shells\naxis_x_m = 0.02\naxis_y_m = 0.02\n", "--cylinder 0.021,0.02 ",
       "the metadata put the axis at (0.02, 0.02) m, not at the (0.021, 0.02) asked", 2},
      {"geometry = planar layers\n", "--cylinder 0.02,0.02 ", "the metadata say the scene is planar layers, not cylindrical shells", 2},
      {"geometry = cylindrical shells\naxis_x_m = 0.02\n", "", "geometry cylindrical shells without axis_x_m and axis_y_m", 1},
  };
  for (const MetaCase& c : cases) {
    write(d / "meta.txt", "flow = annulus\n" + c.meta);
    fs::remove(d / "m.tsv");
    const RunResult m = run("-q " + c.args + "--meta " + (d / "meta.txt").string() + " --wall-types 2,3 --layer-width 1 " + in + " -o " +
                            (d / "m.tsv").string());
    EXPECT_EQ(m.code, c.code) << c.meta << c.args << m.err;
    if (c.code == 0) {
      std::ifstream mf(d / "m.tsv");
      const std::string mtext((std::istreambuf_iterator<char>(mf)), std::istreambuf_iterator<char>());
      EXPECT_EQ(parse_tsv(mtext).column("angular_velocity"), t.column("angular_velocity")) << c.args;
    } else {
      EXPECT_NE(m.err.find(c.error), std::string::npos) << m.err;
      EXPECT_FALSE(fs::exists(d / "m.tsv"));
    }
  }
}

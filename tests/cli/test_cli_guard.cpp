// No tool writes over an input (issue 31): every output option of every tool, given one of the run's
// inputs by its own name, another spelling of it, a symbolic link or a hard link, is refused with one
// line naming both and exit 2, and the input keeps every byte. Two outputs that are one file are
// refused too. The table: tool, arguments built from the staged files, the input to watch.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_util.hpp"

namespace {

const std::string samples = NGF_SAMPLES;

struct GuardCase {
  std::string name;
  std::string command;  // full command line, with {d} for the staging directory
  std::string watched;  // input (relative to {d}) that must keep its bytes
  std::string expect;   // substring of stderr
};

std::string expand(std::string s, const std::string& d) {
  for (std::size_t p; (p = s.find("{d}")) != std::string::npos;) s.replace(p, 3, d);
  return s;
}

class Guard : public ::testing::Test {
 protected:
  fs::path d;
  void SetUp() override {
    // one directory per test: ctest runs the tests of this binary in parallel
    d = tmp() / (std::string("guard-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(d);
    fs::create_directories(d / "sub");
    fs::create_directories(d / "figs");
    const std::string pl = samples + "/planar-V1";
    fs::copy_file(pl + "/dump.planar-V1.txt.zst", d / "dump.zst");
    fs::copy_file(pl + "/meta.planar-V1.txt", d / "meta.txt");
    // layer data, a profile, a parameter file and a PDE solution made by the tools themselves
    ASSERT_EQ(sh(std::string(NGF_BIN) + " -q --meta " + (d / "meta.txt").string() + " " + (d / "dump.zst").string() +
                 " -o " + (d / "part-0001.bins.h5").string()).code, 0);
    fs::copy_file(d / "part-0001.bins.h5", d / "part-0002.bins.h5");
    // the 20 long profiles, as pr/FLOW.tsv
    fs::create_directories(d / "pr");
    for (const auto& e : fs::directory_iterator(samples + "/profiles-long")) {
      const std::string n = e.path().filename().string();
      if (n.size() > 12 && n.substr(n.size() - 12) == ".profile.tsv") fs::copy_file(e.path(), d / "pr" / (n.substr(0, n.size() - 12) + ".tsv"));
    }
    ASSERT_EQ(sh(std::string(NGF_FIT) + " -q " + (d / "pr").string() + "/*.tsv -o " + (d / "params.tsv").string()).code, 0);
    ASSERT_EQ(sh(std::string(NGF_PDE) + " -q --params " + (d / "params.tsv").string() + " " +
                 (d / "pr/chute-fv-60.tsv").string() + " -o " + (d / "p.pde.tsv").string()).code, 0);
    fs::create_symlink("pr/chute-fv-60.tsv", d / "link.tsv");
    fs::create_hard_link(d / "pr/chute-fv-60.tsv", d / "hard.tsv");
    fs::create_symlink("missing-target.tsv", d / "dangling.tsv");
    fs::copy_file(d / "p.pde.tsv", d / "figs" / "g_chute-fv-60.dat");
  }
};

TEST_F(Guard, EveryOutputOntoAnInputIsRefusedAndTheInputKeepsItsBytes) {
  const std::string bin = NGF_BIN, avg = NGF_AVERAGE, fit = NGF_FIT, pde = NGF_PDE, cmp = NGF_COMPARE, acc = NGF_ACCURACY;
  const std::string fitin = "{d}/pr/*.tsv";
  const std::string refuse = "refusing to write over an input";
  const std::vector<GuardCase> cases = {
      // the five rows
      {"average -o onto a part", avg + " {d}/part-0001.bins.h5 -o {d}/part-0001.bins.h5", "part-0001.bins.h5",
       "ngf-average: the output '{d}/part-0001.bins.h5' is the input '{d}/part-0001.bins.h5': " + refuse},
      {"bin -o onto the dump", bin + " --meta {d}/meta.txt {d}/dump.zst -o {d}/dump.zst", "dump.zst",
       "ngf-bin: the output '{d}/dump.zst' is the input '{d}/dump.zst'"},
      {"fit -o onto the first profile", fit + " " + fitin + " -o {d}/pr/planar-V1.tsv", "pr/planar-V1.tsv",
       "ngf-fit: the output '{d}/pr/planar-V1.tsv' is the input '{d}/pr/planar-V1.tsv'"},
      {"pde -o onto the profile", pde + " --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o {d}/pr/chute-fv-60.tsv", "pr/chute-fv-60.tsv",
       "ngf-pde-solve: the output '{d}/pr/chute-fv-60.tsv' is the input '{d}/pr/chute-fv-60.tsv'"},
      {"pde -o through a symlink", pde + " --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o {d}/link.tsv", "pr/chute-fv-60.tsv",
       "the output '{d}/link.tsv' is the input '{d}/pr/chute-fv-60.tsv'"},
      // other spellings: a hard link, ./a/../a, the input read through a link
      {"pde -o a hard link", pde + " --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o {d}/hard.tsv", "pr/chute-fv-60.tsv", refuse},
      {"pde -o sub/../name", pde + " --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o {d}/sub/../pr/chute-fv-60.tsv", "pr/chute-fv-60.tsv", refuse},
      {"pde input is the link", pde + " --params {d}/params.tsv {d}/link.tsv -o {d}/pr/chute-fv-60.tsv", "pr/chute-fv-60.tsv", refuse},
      {"pde -o onto the parameter file", pde + " --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o {d}/params.tsv", "params.tsv", refuse},
      {"pde stdout redirected onto the profile", pde + " --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o - >> {d}/hard.tsv",
       "pr/chute-fv-60.tsv", "the output standard output is the input '{d}/pr/chute-fv-60.tsv'"},
      // every output option of every tool
      {"average -o onto the second part", avg + " {d}/part-0001.bins.h5 {d}/part-0002.bins.h5 -o {d}/part-0002.bins.h5",
       "part-0002.bins.h5", refuse},
      {"average stdin redirected from the output", avg + " - -o {d}/part-0001.bins.h5 < {d}/part-0001.bins.h5", "part-0001.bins.h5",
       "the output '{d}/part-0001.bins.h5' is the input standard input"},
      {"bin -o onto --meta", bin + " --meta {d}/meta.txt {d}/dump.zst -o {d}/meta.txt", "meta.txt", refuse},
      {"bin -o onto a pattern's file", bin + " --meta {d}/meta.txt '{d}/dump.*' -o {d}/dump.zst", "dump.zst", refuse},
      {"fit --report onto a profile", fit + " " + fitin + " -o {d}/new.tsv --report {d}/pr/chute-fv-90.tsv", "pr/chute-fv-90.tsv", refuse},
      {"fit --collapse-data onto a profile (hard link)", fit + " " + fitin + " -o {d}/new.tsv --collapse-data {d}/hard.tsv",
       "pr/chute-fv-60.tsv", refuse},
      {"fit two outputs, one file", fit + " " + fitin + " -o {d}/new.tsv --report {d}/sub/../new.tsv", "pr/planar-V1.tsv",
       "the outputs '{d}/new.tsv' and '{d}/sub/../new.tsv' are the same file"},
      {"fit an output through a dangling link onto another output", fit + " " + fitin +
       " -o {d}/missing-target.tsv --report {d}/dangling.tsv", "pr/planar-V1.tsv", "are the same file"},
      {"compare -o onto --params", cmp + " -q --params {d}/params.tsv --pde {d}/p.pde.tsv {d}/pr/chute-fv-60.tsv -o {d}/params.tsv",
       "params.tsv", refuse},
      {"compare --report onto --pde", cmp + " -q --params {d}/params.tsv --pde {d}/p.pde.tsv {d}/pr/chute-fv-60.tsv --report {d}/p.pde.tsv",
       "p.pde.tsv", refuse},
      {"compare -o onto a profile (symlink)", cmp + " -q --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o {d}/link.tsv",
       "pr/chute-fv-60.tsv", refuse},
      {"compare --figures where an input is a figure file", cmp + " -q --params {d}/params.tsv {d}/figs/g_chute-fv-60.dat "
       "{d}/pr/chute-fv-60.tsv -o {d}/s.tsv --figures {d}/figs", "figs/g_chute-fv-60.dat",
       "the input '{d}/figs/g_chute-fv-60.dat' is in the output directory '{d}/figs'"},
      {"accuracy -o onto the table", acc + " {d}/pr/chute-fv-60.tsv -o {d}/pr/chute-fv-60.tsv", "pr/chute-fv-60.tsv", refuse},
      {"accuracy -o onto the reference", acc + " {d}/pr/chute-fv-60.tsv -r {d}/pr/chute-fv-90.tsv -o {d}/pr/chute-fv-90.tsv",
       "pr/chute-fv-90.tsv", refuse},
      {"accuracy -o onto --params", acc + " {d}/pr/chute-fv-60.tsv --params {d}/params.tsv -o {d}/params.tsv", "params.tsv", refuse},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path watched = d / c.watched;
    const std::string before = slurp(watched);
    ASSERT_FALSE(before.empty());
    const RunResult r = sh(expand(c.command, d.string()));
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(expand(c.expect, d.string())), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
    EXPECT_TRUE(slurp(watched) == before) << "the input " << c.watched << " changed";
    EXPECT_TRUE(fs::is_symlink(d / "link.tsv"));
  }
}

// The guard refuses only what it must: a new name, a name beside the input, the same name in another
// directory, and stdout to a pipe all go through.
TEST_F(Guard, DistinctOutputsGoThrough) {
  const std::string pde = NGF_PDE;
  for (const std::string out : {"{d}/new.pde.tsv", "{d}/sub/chute-fv-60.tsv", "- > /dev/null", "- | cat > /dev/null"}) {
    SCOPED_TRACE(out);
    const RunResult r = sh(expand(pde + " -q --params {d}/params.tsv {d}/pr/chute-fv-60.tsv -o " + out, d.string()));
    EXPECT_EQ(r.code, 0) << r.err;
  }
  const RunResult r = sh(expand(std::string(NGF_AVERAGE) + " -q {d}/part-0001.bins.h5 -o {d}/figs/new.tsv", d.string()));
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace

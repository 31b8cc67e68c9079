// core: running a program without a shell.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/process.hpp"

namespace fs = std::filesystem;
using ngf::core::run_program;

namespace {
fs::path dir() {
  const fs::path d = fs::path(NGF_TEST_TMP) / "process";
  fs::create_directories(d);
  return d;
}
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

// The argument vector reaches the program as given (spaces and quotes need no quoting), in the working
// directory asked for, its output in the log; the exit status comes back; a program that does not exist
// gives 127.
TEST(Process, ArgumentsDirectoryLogAndStatus) {
  const fs::path log = dir() / "run.log";
  EXPECT_EQ(run_program({"sh", "-c", "pwd; printf '%s|' \"$0\" \"$1\"; exit 3", "a b", "it's"}, (dir() / "..").string(), log.string()), 3);
  const std::string out = slurp(log);
  EXPECT_NE(out.find(fs::canonical(dir() / "..").string() + "\n"), std::string::npos) << out;
  EXPECT_NE(out.find("a b|it's|"), std::string::npos) << out;
  EXPECT_EQ(run_program({"true"}, ".", log.string()), 0);
  EXPECT_EQ(run_program({"ngf-no-such-program-xyz"}, ".", log.string()), 127);
  EXPECT_EQ(run_program({"sh", "-c", "kill -TERM $$"}, ".", log.string()), 128 + 15);
}

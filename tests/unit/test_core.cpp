// core: running a program without a shell.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/given.hpp"
#include "core/process.hpp"

namespace fs = std::filesystem;
using ngf::core::run_program;
namespace core = ngf::core;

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

// core::check_given: the one rule for a value the user gives that the data can contradict
TEST(GivenValue, AgreesWithinItsToleranceAndNotBeyond) {
  const core::GivenCheck c{"the grain diameter d", "the grains' mean diameter", "run.dump:1", 0.05, core::Remedy::drop_or_trust_diameter, "", "given"};
  EXPECT_EQ(core::check_given(1.04, core::Given::option, 1.0, false, c).source, "given (1.04; agrees with the grains' mean diameter, 1)");
  EXPECT_THROW(core::check_given(1.06, core::Given::option, 1.0, false, c), core::UsageError);
  EXPECT_THROW(core::check_given(0.94, core::Given::option, 1.0, false, c), core::UsageError);
  EXPECT_DOUBLE_EQ(core::check_given(0.96, core::Given::option, 1.0, false, c).value, 0.96);
  // a zero agrees with a zero only (a flow without a top wall carries P_wall 0)
  EXPECT_EQ(core::check_given(0, core::Given::option, 0.0, false, c).value, 0);
  EXPECT_THROW(core::check_given(1e-9, core::Given::option, 0.0, false, c), core::UsageError);
}

TEST(GivenValue, TrustedOrNotCarriedIsUsedAndSaidSo) {
  const core::GivenCheck c{"the solid density", "the grains' masses over their volumes", "run.dump:1", 0.02, core::Remedy::drop_or_trust_density, "m.txt", "given"};
  EXPECT_EQ(core::check_given(1000, core::Given::option, 2500.0, true, c).source,
            "given (1000; trusted over the grains' masses over their volumes, 2500)");
  EXPECT_EQ(core::check_given(1000, core::Given::metadata, std::nullopt, false, c).source, "the metadata's (1000; the data do not carry it)");
}

TEST(GivenValue, AnOptionIsAUsageErrorAMetadataFileAnInputError) {
  const core::GivenCheck c{"the time step", "ITEM: TIME's spacing", "run.dump:9", 1e-4, core::Remedy::drop_or_trust_time_step, "meta.txt", "given"};
  try {
    core::check_given(2e-6, core::Given::option, 1e-6, false, c);
    FAIL() << "no error";
  } catch (const core::UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "run.dump:9: the time step given, 2e-06, contradicts ITEM: TIME's spacing, 1e-06");
    EXPECT_EQ(e.remedy(), core::Remedy::drop_or_trust_time_step);
  }
  try {
    core::check_given(2e-6, core::Given::metadata, 1e-6, false, c);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "run.dump:9: the time step in meta.txt, 2e-06, contradicts ITEM: TIME's spacing, 1e-06");
    EXPECT_EQ(e.remedy(), core::Remedy::check_metadata);
  }
}

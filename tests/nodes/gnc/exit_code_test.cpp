// nodes/gnc/exit_code.hpp: every gnc verb maps errors to exit codes there (0 success, 1 the run
// failed, 2 bad input); and verbs of several families, run as a user runs them, return those codes.
#include "exit_code.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace {

using gnc::cli::input;
using gnc::cli::run_verb;

TEST(ExitCode, TheBodysOwnCodeIsReturned) {
  std::ostringstream err;
  EXPECT_EQ(run_verb("v", [] { return 0; }, err), 0);
  EXPECT_EQ(run_verb("v", [] { return 1; }, err), 1);
  EXPECT_EQ(run_verb("v", [] { return 3; }, err), 3);
  EXPECT_EQ(err.str(), "");
}

TEST(ExitCode, WhatTheInputStageThrowsIsBadInput) {
  std::ostringstream err;
  const int code = run_verb("gnc prepare", [] {
    input([]() -> int { throw std::runtime_error("x.yaml:3: entry.altitude_m: not a number"); });
    return 0;
  }, err);
  EXPECT_EQ(code, gnc::cli::kBadInput);
  EXPECT_EQ(err.str(), "gnc prepare: x.yaml:3: entry.altitude_m: not a number\n");
}

TEST(ExitCode, InvalidArgumentIsBadInputAnywhere) {
  std::ostringstream err;
  EXPECT_EQ(run_verb("v", []() -> int { throw std::invalid_argument("--calls: 0"); }, err), 2);
  EXPECT_EQ(err.str(), "v: --calls: 0\n");
}

TEST(ExitCode, AnyOtherErrorIsAFailedRun) {
  std::ostringstream err;
  EXPECT_EQ(run_verb("v", []() -> int { throw std::runtime_error("solver diverged"); }, err), 1);
  EXPECT_EQ(err.str(), "v: solver diverged\n");
  // A verb that documents another code for a failed run (gnc replay --drive: 3) keeps 2 for bad input.
  EXPECT_EQ(run_verb("v", []() -> int { throw std::runtime_error("node died"); }, err, 3), 3);
  EXPECT_EQ(run_verb("v", []() -> int { throw gnc::cli::BadInput("no such node"); }, err, 3), 2);
}

TEST(ExitCode, InputPassesItsValueOn) {
  EXPECT_EQ(input([] { return std::string("catalog"); }), "catalog");
  EXPECT_THROW(input([]() -> int { throw std::logic_error("x"); }), gnc::cli::BadInput);
}

// The gnc binary, as a user runs it: exit code of `gnc ARGS` (output discarded).
int gnc(const std::string& args) {
  const std::string cmd = std::string(GNC_BIN_DIR) + "/gnc " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class GncVerbs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("gnc_cli_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "not_a_catalog.gnccat") << "GNCCAT? no\n";
    std::ofstream(dir_ / "bad.yaml") << "entry: {altitude_m: high}\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

TEST_F(GncVerbs, BadInputExitsTwo) {
  EXPECT_EQ(gnc("prepare " + file("bad.yaml") + " --out " + file("c.gnccat")), 2);
  EXPECT_EQ(gnc("prepare " + std::string(GNC_SOURCE_DIR) + "/scenarios/mpl_nominal.yaml --method euler --out " +
                file("c.gnccat")), 2);
  EXPECT_EQ(gnc("bench guidance " + file("not_a_catalog.gnccat")), 2);
  EXPECT_EQ(gnc("bench guidance " + file("missing.gnccat")), 2);
  EXPECT_EQ(gnc("analyze theta-scan " + file("not_a_catalog.gnccat")), 2);
  EXPECT_EQ(gnc("analyze correction-space " + file("not_a_catalog.gnccat")), 2);
  EXPECT_EQ(gnc("analyze example-catalog " + file("rc.gnccat") + " --references 1000 --stride 1000"), 2);
  EXPECT_EQ(gnc("replay " + file("missing.mcap") + " --drive navigation --compare"), 2);
  EXPECT_EQ(gnc("replay " + file("missing.mcap")), 2);  // the publisher: a recording refused at the door
  EXPECT_FALSE(std::filesystem::exists(file("c.gnccat")));
}

TEST_F(GncVerbs, AFailedRunExitsOne) {
  EXPECT_EQ(gnc("bag info " + file("not_a_catalog.gnccat")), 1);  // not an MCAP file: nothing to read
}

}  // namespace

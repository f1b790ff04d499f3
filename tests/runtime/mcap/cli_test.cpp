// `gnc bag info` and `gnc bag recover`: output and exit codes (0 ok, 1 bad file, 2 bad usage).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include "gnc/mcap/writer.hpp"
#include "test_util.hpp"

namespace gnc::mcap {
namespace {

struct CliRun {
  int exit_code = -1;
  std::string output;
};

CliRun gnc(const std::string& args) {
  CliRun r;
  FILE* p = popen((std::string("'" GNC_CLI "' ") + args + " 2>&1").c_str(), "r");
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(BagCli, InfoRecoverAndExitCodes) {
  test::TempDir dir;
  {
    Writer w;
    WriterOptions opt;
    opt.chunk = {1u << 30, 0, 0};  // chunks only where flush_chunk is called
    w.open(dir.file("run.mcap"), opt);
    test::write_sample(w, 2, 100);
    w.flush_chunk();
  }  // left unclosed: run.mcap.tmp
  CliRun r = gnc("bag info " + dir.file("run.mcap.tmp"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("gnc bag recover"), std::string::npos) << r.output;

  r = gnc("bag recover " + dir.file("run.mcap.tmp"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("recovered 100 messages in 1 chunks, 1 schemas, 2 channels and 0 metadata records to " +
                          dir.file("run.mcap")),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("dropped"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("unverified"), std::string::npos) << r.output;

  r = gnc("bag info " + dir.file("run.mcap"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("Messages:          100\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Topic: /t0 | Type: gnc::msg::Tick"), std::string::npos) << r.output;

  r = gnc("bag recover " + dir.file("run.mcap") + " --out " + dir.file("copy.mcap"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("copy.mcap")));

  r = gnc("bag info " + dir.file("missing.mcap"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("missing.mcap: cannot open"), std::string::npos) << r.output;

  EXPECT_EQ(gnc("bag info").exit_code, 2);
  EXPECT_EQ(gnc("bag").exit_code, 2);
  EXPECT_EQ(gnc("bag recover a b c").exit_code, 2);
}

}  // namespace
}  // namespace gnc::mcap

// Every file of idl/ compiles as it is with a second vendor's IDL compiler, Eclipse Cyclone DDS's
// idlc (C language mapping, no -f case-sensitive): what a user writing an own node in C does
// (docs/topics.md "Writing your own node"). fastddsgen compiles the same files in every build.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct Compiled {
  int status = -1;
  std::string output;
};

Compiled idlc(const fs::path& idl, const fs::path& out) {
  const std::string cmd = "'" GNC_IDLC "' -o '" + out.string() + "' '" + idl.string() + "' 2>&1";
  Compiled c;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return c;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) c.output += buf;
  const int st = ::pclose(p);
  c.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return c;
}

TEST(IdlCyclone, IdlcCompilesEveryFileOfIdlAsItIs) {
  const fs::path out = fs::temp_directory_path() / ("gnc-idlc-" + std::to_string(::getpid()));
  fs::create_directories(out);
  int files = 0;
  for (const auto& e : fs::directory_iterator(GNC_IDL_DIR)) {
    if (e.path().extension() != ".idl") continue;
    ++files;
    const Compiled c = idlc(e.path(), out);
    EXPECT_EQ(c.status, 0) << e.path().filename() << ":\n" << c.output;
    EXPECT_EQ(c.output.find("error"), std::string::npos) << e.path().filename() << ":\n" << c.output;
    const fs::path header = out / e.path().filename().replace_extension(".h");
    EXPECT_TRUE(fs::exists(header)) << header;
  }
  EXPECT_EQ(files, 8);  // one file per topic (docs/topics.md)
  fs::remove_all(out);
}

}  // namespace

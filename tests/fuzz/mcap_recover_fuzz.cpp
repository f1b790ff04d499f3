// MCAP recovery (mcap::recover on bytes in memory): any input either is refused with mcap::Error
// (not an MCAP file) or gives an output file that opens, verifies, and holds exactly the
// messages recover says it kept; recovering that output again keeps every message and metadata
// record and drops nothing.
// Outputs go to a private folder, removed at exit, under $GNC_FUZZ_TMPDIR (scripts/fuzz.sh sets
// it), else /dev/shm (the writer fsyncs: memory is fast), else the system's temporary folder.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "gnc/mcap/error.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/recover.hpp"

namespace {

class Folder {
 public:
  Folder() {
    const char* env = std::getenv("GNC_FUZZ_TMPDIR");
    const std::filesystem::path base = env && *env                       ? std::filesystem::path(env)
                                       : ::access("/dev/shm", W_OK) == 0 ? std::filesystem::path("/dev/shm")
                                                                         : std::filesystem::temp_directory_path();
    std::string pattern = (base / "gnc_fuzz_recover_XXXXXX").string();
    if (!::mkdtemp(pattern.data())) gnc::fuzz::fail("cannot create a folder under " + base.string());
    path_ = pattern;
  }
  ~Folder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const char* name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

std::uint64_t checked_messages(const std::string& path) {
  const gnc::mcap::Reader r(path);
  const gnc::mcap::VerifyReport v = r.verify();
  std::uint64_t streamed = 0;
  gnc::mcap::MessageStream s = r.messages();
  gnc::mcap::Message m;
  while (s.next(m)) ++streamed;
  gnc::fuzz::check(streamed == v.messages, "the recovered file streams another count than it verifies");
  return streamed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gnc;
  static const Folder folder;
  const std::string out = folder.file("out.mcap"), again = folder.file("again.mcap");
  mcap::RecoverResult res;
  try {
    res = mcap::recover("fuzz.mcap", std::vector<std::uint8_t>(data, data + size), out);
  } catch (const mcap::Error&) {
    return 0;
  }
  try {
    fuzz::check(checked_messages(out) == res.messages, "the recovered file holds another count than recover says");
    const mcap::RecoverResult second = mcap::recover(out, again);
    fuzz::check(second.messages == res.messages && second.metadata == res.metadata && second.chunks_dropped == 0 &&
                    second.dropped.empty() && second.stop_reason.empty(),
                "recovering a recovered file changes it: " + second.stop_reason +
                    (second.dropped.empty() ? "" : " " + second.dropped.front()));
  } catch (const mcap::Error& e) {
    fuzz::fail(std::string("the recovered file is not valid: ") + e.what());
  }
  return 0;
}

// MCAP reader (mcap::Reader on bytes in memory): any input either opens or throws mcap::Error
// naming the file (any other exception escapes and is a crash). A file that opens streams its
// messages, passes or fails verify() with mcap::Error, and when both succeed they count the same
// messages; `gnc bag info`'s text and the metadata records are read the same way.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.hpp"
#include "gnc/mcap/error.hpp"
#include "gnc/mcap/info.hpp"
#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/reader.hpp"

namespace {

const std::string kName = "fuzz.mcap";

void expect_named(const gnc::mcap::Error& e) {
  gnc::fuzz::check(std::string(e.what()).rfind(kName + ":", 0) == 0, std::string("error without the file name: ") + e.what());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gnc;
  const std::vector<std::uint8_t> bytes(data, data + size);
  try {
    mcap::read_metadata(kName, bytes);
  } catch (const mcap::Error& e) {
    expect_named(e);
  }
  try {
    const mcap::Reader r(kName, bytes);
    mcap::info_text(r);
    std::uint64_t streamed = 0;
    bool stream_ok = true;
    try {
      mcap::MessageStream s = r.messages();
      mcap::Message m;
      while (s.next(m)) ++streamed;
    } catch (const mcap::Error& e) {
      expect_named(e);
      stream_ok = false;
    }
    const mcap::VerifyReport v = r.verify();
    if (stream_ok)
      fuzz::check(v.messages == streamed, "verify counts " + std::to_string(v.messages) + " messages, the stream " +
                                              std::to_string(streamed));
  } catch (const mcap::Error& e) {
    expect_named(e);
  }
  return 0;
}

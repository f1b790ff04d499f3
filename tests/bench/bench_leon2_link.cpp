// Round trip of one framed request (24-byte payload) and its reply between the host and the
// LEON2 test loop: qemu-sparc over stdin/stdout pipes, and qemu-system-sparc over the
// APBUART connected to a loopback TCP socket (TCP_NODELAY). Needs the images of the
// leon2_images test (build tree tests/leon2/images).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include "pipe_child.hpp"

namespace {

const std::string kImages = LEON2_IMAGE_DIR;
const std::string kScripts = LEON2_SCRIPTS_DIR;

void round_trips(benchmark::State &state, int to, int from) {
  leon2link::Reply r{};
  if (!leon2link::read_reply(from, &r)) {
    state.SkipWithError("no ready message from the guest");
    return;
  }
  std::uint32_t seq = 1;
  for (auto _ : state) {
    if (!leon2link::send_request(to, seq, leon2demo::Osc{0.3, 0.1}, 10) || !leon2link::read_reply(from, &r) ||
        r.seq != seq) {
      state.SkipWithError("broken link");
      return;
    }
    seq++;
  }
}

void BM_PipeRoundTripUserMode(benchmark::State &state) {
  leon2link::Child c({"qemu-sparc", "-cpu", "LEON2", kImages + "/pipe_server.elf"});
  round_trips(state, c.to(), c.from());
}
BENCHMARK(BM_PipeRoundTripUserMode)->Unit(benchmark::kMicrosecond);

void BM_UartSocketRoundTripBareMetal(benchmark::State &state) {
  leon2link::Listener l;
  leon2link::Child c({kScripts + "/run.sh", "--bare", "--serial-tcp", std::to_string(l.port()),
                      kImages + "/pipe_server_bare.elf"});
  const int s = l.accept_one(60000);
  if (s < 0) {
    state.SkipWithError("QEMU did not connect");
    return;
  }
  round_trips(state, s, s);
  close(s);
  c.terminate();
}
BENCHMARK(BM_UartSocketRoundTripBareMetal)->Unit(benchmark::kMicrosecond);

}  // namespace

// Writer throughput: 200-byte CDR-like samples (encapsulation header, tick, 24 slowly varying
// doubles, as a TruthState) round-robin on 20 channels, 1 MiB chunks. The timed part is the
// write loop with its chunk compression and file writes; close (summary, fsync) is excluded.
// Wall-clock rates: items_per_second = samples/s, bytes_per_second = payload bytes/s;
// ratio = payload bytes / file bytes (record framing and message indexes included).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "gnc/mcap/writer.hpp"

namespace {

constexpr int kChannels = 20;
constexpr int kSamples = 50000;
constexpr size_t kSampleBytes = 200;

std::vector<uint8_t> sample(int i, int channel) {
  std::vector<uint8_t> b(kSampleBytes, 0);
  b[1] = 0x01;  // CDR little endian
  const uint32_t tick = static_cast<uint32_t>(i / kChannels);
  std::memcpy(&b[4], &tick, 4);
  for (int k = 0; k < 24; ++k) {
    const double v = 1000.0 * channel + std::sin(0.001 * i + k) * (k + 1);
    std::memcpy(&b[8 + 8 * k], &v, 8);
  }
  return b;
}

void BM_Write(benchmark::State& state, gnc::mcap::Compression compression) {
  std::vector<std::vector<uint8_t>> data;
  for (int i = 0; i < kSamples; ++i) data.push_back(sample(i, i % kChannels));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("gnc_bench_mcap_" + std::to_string(getpid()) + ".mcap")).string();
  uint64_t file_bytes = 0;
  for (auto _ : state) {
    gnc::mcap::Writer w;
    gnc::mcap::WriterOptions opt;
    opt.compression = compression;
    w.open(path, opt);
    std::vector<uint16_t> ch;
    for (int c = 0; c < kChannels; ++c)
      ch.push_back(w.add_channel("/topic" + std::to_string(c), "cdr", 0));
    std::vector<uint32_t> seq(kChannels, 0);
    for (int i = 0; i < kSamples; ++i) {
      const int c = i % kChannels;
      const uint64_t t = 1000000ull * static_cast<uint64_t>(i);
      w.write(ch[c], ++seq[c], t, t, data[i].data(), data[i].size());
    }
    w.flush_chunk();
    state.PauseTiming();
    w.close();
    file_bytes = w.bytes_written();
    state.ResumeTiming();
  }
  std::remove(path.c_str());
  state.SetItemsProcessed(state.iterations() * kSamples);
  state.SetBytesProcessed(state.iterations() * kSamples * static_cast<int64_t>(kSampleBytes));
  state.counters["ratio"] = static_cast<double>(kSamples * kSampleBytes) / file_bytes;
}

}  // namespace

BENCHMARK_CAPTURE(BM_Write, none, gnc::mcap::Compression::None)
    ->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, lz4, gnc::mcap::Compression::Lz4)
    ->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Write, zstd, gnc::mcap::Compression::Zstd)
    ->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

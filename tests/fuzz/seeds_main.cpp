// gnc_fuzz_seeds: writes the seed inputs of corpus/ that are not copied from the repository
// (make_seeds.sh runs it; docs/testing.md says where each seed comes from), one folder per format:
//   atmosphere_csv, aero_csv   the builtin tables (every knot; atmosphere every 2 km of its knots)
//   wind_csv                   the campaign's sine wind (Section 6.5.1) sampled every 2 km
//   catalog                    the small synthetic catalog of the format tests, with and without
//                              multipliers
//   mcap                       --recording FILE: its first messages of at most 1 KiB and its
//                              metadata, rewritten
//                              in 2 KiB chunks with each compression, and one file never closed
//   link                       --link NAME=FILE (host_to_guest or guest_to_host bytes captured on
//                              the LEON2 link): its frames in order, runs of step frames cut to
//                              two, up to 64 KiB and two update frames
// Usage: gnc_fuzz_seeds CORPUS_DIR [--recording FILE] [--link NAME=FILE]...
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "../flight/feedback_law/small_catalog.hpp"
#include "gnc/feedback_law/catalog.hpp"
#include "gnc/mcap/metadata.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/writer.hpp"
#include "gnc/models/aerodynamics.hpp"
#include "gnc/models/atmosphere_model.hpp"
#include "gnc/models/constants.hpp"
#include "gnc/sim/wind_profile.hpp"
#include "gnc/wire/frame.hpp"
#include "gnc/wire/guest_messages.hpp"

namespace fs = std::filesystem;
using namespace gnc;

namespace {

constexpr std::size_t kMessages = 60;      // messages of the short recordings
constexpr std::size_t kMessageBytes = 1024;  // ... each at most this long
constexpr std::size_t kLinkBytes = 65536;    // at most this much of a link capture
constexpr int kUpdates = 2;                  // ... and this many update requests or replies

void write_file(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  std::cout << path.string() << ": " << bytes.size() << " bytes\n";
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void tables(const fs::path& dir) {
  for (models::AtmosphereVariant v : {models::AtmosphereVariant::Nominal, models::AtmosphereVariant::ColdClear,
                                      models::AtmosphereVariant::WarmDusty}) {
    const models::AtmosphereTable t = models::make_atmosphere(v);
    std::string csv = std::string("# builtin atmosphere ") + models::to_string(v) + "\naltitude_m,density_kgm3,sound_speed_mps\n";
    double next = -1e300;
    for (std::size_t i = 0; i < t.altitudes().size(); ++i) {
      if (t.altitudes()[i] < next && i + 1 < t.altitudes().size()) continue;
      next = t.altitudes()[i] + 2000.0;
      csv += num(t.altitudes()[i]) + "," + num(t.densities()[i]) + "," + num(t.sound_speeds()[i]) + "\n";
    }
    write_file(dir / "atmosphere_csv" / (std::string("builtin_") + models::to_string(v) + ".csv"), csv);
  }
  const models::AeroTable a = models::AeroTable::representative();
  std::string csv = "# builtin aerodynamics (representative 70-degree sphere-cone)\nmach,cd,cl\n";
  for (double m : a.machs()) csv += num(m) + "," + num(a.eval(m).cd) + "," + num(a.eval(m).cl) + "\n";
  write_file(dir / "aero_csv" / "builtin_representative.csv", csv);

  sim::WindSineProfile p;  // a campaign case: 180 m/s at entry, 30 m/s at the chute
  p.amplitude_entry_mps = 180.0;
  p.amplitude_chute_mps = 30.0;
  p.wavelength_m = 17e3;
  p.phase_rad = 0.7;
  p.direction_rad = 2.0;
  const sim::WindProfile w = sim::WindProfile::sine(p);
  csv = "# the campaign's sine wind sampled every 2 km\naltitude_m,north_mps,east_mps\n";
  for (double h = 0.0; h <= 130e3; h += 2e3) csv += num(h) + "," + num(w.at(h)[0]) + "," + num(w.at(h)[1]) + "\n";
  write_file(dir / "wind_csv" / "campaign_sine.csv", csv);
}

void catalogs(const fs::path& dir) {
  for (bool multipliers : {true, false}) {
    const std::vector<std::uint8_t> b = feedback_law::encode(feedback_law::test::small_catalog(multipliers));
    write_file(dir / "catalog" / (multipliers ? "small.gncs" : "small_no_multipliers.gncs"), std::string(b.begin(), b.end()));
  }
}

// The first kMessages short messages of `recording` with its schemas, channels and metadata.
void recordings(const fs::path& dir, const std::string& recording) {
  const mcap::Reader r(recording);
  const std::vector<mcap::Metadata> metadata = mcap::read_metadata(recording);
  std::vector<mcap::Message> messages;
  mcap::MessageStream s = r.messages();
  mcap::Message m;
  while (messages.size() < kMessages && s.next(m))
    if (m.data.size() <= kMessageBytes) messages.push_back(m);
  const fs::path tmp = fs::temp_directory_path() / "gnc_fuzz_seeds.mcap";
  auto write = [&](mcap::Compression c, bool close) {
    mcap::WriterOptions o;
    o.compression = c;
    o.chunk.bytes = 2048;
    o.profile = r.header().profile;
    mcap::Writer w;
    w.open(tmp.string(), o);
    for (const mcap::Metadata& md : metadata) w.add_metadata(md.name, md.metadata);
    std::map<std::uint16_t, std::uint16_t> channel;
    for (const auto& [id, ch] : r.channels()) {
      std::uint16_t schema = 0;
      if (ch.schema_id != 0) {
        const mcap::Schema& sc = r.schemas().at(ch.schema_id);
        schema = w.add_schema(sc.name, sc.encoding, sc.data);
      }
      channel[id] = w.add_channel(ch.topic, ch.message_encoding, schema, ch.metadata);
    }
    for (const mcap::Message& x : messages)
      w.write(channel.at(x.channel_id), x.sequence, x.log_time, x.publish_time, x.data.data(), x.data.size());
    if (close) {
      w.close();
      return read_file(tmp.string());
    }
    w.flush_chunk();
    const std::string bytes = read_file(w.temp_path());
    fs::remove(w.temp_path());
    return bytes;
  };
  write_file(dir / "mcap" / "short_zstd.mcap", write(mcap::Compression::Zstd, true));
  write_file(dir / "mcap" / "short_lz4.mcap", write(mcap::Compression::Lz4, true));
  write_file(dir / "mcap" / "short_none.mcap", write(mcap::Compression::None, true));
  write_file(dir / "mcap" / "unclosed_none.mcap", write(mcap::Compression::None, false));
  fs::remove(tmp);
}

// The frames of a capture in order, without the third and later of a run of step frames (so
// that the set-up, the catalog and the first update requests come early), up to kLinkBytes and
// kUpdates update frames (each costs a Theta update).
std::string thinned(const std::string& capture) {
  wire::FrameDecoder d;
  d.push(reinterpret_cast<const std::uint8_t*>(capture.data()), capture.size());
  std::string out;
  wire::Frame f;
  int steps = 0, updates = 0;
  while (d.next(f)) {
    const bool step = f.type == static_cast<std::uint8_t>(wire::MsgType::StepRequest) ||
                      f.type == static_cast<std::uint8_t>(wire::MsgType::StepReply);
    const bool update = f.type == static_cast<std::uint8_t>(wire::MsgType::UpdateRequest) ||
                        f.type == static_cast<std::uint8_t>(wire::MsgType::UpdateReply);
    steps = step ? steps + 1 : 0;
    if (steps > 2) continue;
    if (update && ++updates > kUpdates) break;
    const std::vector<std::uint8_t> b = wire::encode_frame(f.type, f.payload);
    if (out.size() + b.size() > kLinkBytes) break;
    out.append(b.begin(), b.end());
  }
  return out;
}

void link(const fs::path& dir, const std::string& spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos) throw std::invalid_argument("--link " + spec + ": expected NAME=FILE");
  write_file(dir / "link" / (spec.substr(0, eq) + ".bin"), thinned(read_file(spec.substr(eq + 1))));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: gnc_fuzz_seeds CORPUS_DIR [--recording FILE] [--link NAME=FILE]...\n";
    return 2;
  }
  try {
    const fs::path dir = argv[1];
    tables(dir);
    catalogs(dir);
    for (int i = 2; i + 1 < argc; i += 2) {
      const std::string opt = argv[i];
      if (opt == "--recording")
        recordings(dir, argv[i + 1]);
      else if (opt == "--link")
        link(dir, argv[i + 1]);
      else
        throw std::invalid_argument("unknown option " + opt);
    }
  } catch (const std::exception& e) {
    std::cerr << "gnc_fuzz_seeds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

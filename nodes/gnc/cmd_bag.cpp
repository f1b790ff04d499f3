// gnc bag info FILE                   summary of a recording (like `ros2 bag info`)
// gnc bag recover FILE [--out FILE]   rebuild a valid MCAP file from an unfinished or damaged one,
//                                     naming every record it dropped or could not check
// Exit codes: 0 success, 1 bad or unreadable file (the message says what is wrong), 2 bad usage.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "gnc/mcap/error.hpp"
#include "gnc/mcap/info.hpp"
#include "gnc/mcap/reader.hpp"
#include "gnc/mcap/recover.hpp"
#include "exit_code.hpp"
#include "registry.hpp"

namespace {

struct BagArgs {
  std::string file;
  std::string out;
};

int run_info(const BagArgs& a) {
  gnc::mcap::Reader reader(a.file);
  reader.verify();
  std::cout << gnc::mcap::info_text(reader);
  return gnc::cli::kSuccess;
}

int run_recover(const BagArgs& a) {
  const std::string out = a.out.empty() ? gnc::mcap::default_recover_output(a.file) : a.out;
  const gnc::mcap::RecoverResult r = gnc::mcap::recover(a.file, out);
  std::cout << "recovered " << r.messages << " messages in " << r.chunks_kept << " chunks, " << r.schemas
            << " schemas, " << r.channels << " channels and " << r.metadata << " metadata records to "
            << r.output << '\n';
  if (r.chunks_dropped > 0) std::cout << "dropped " << r.chunks_dropped << " damaged chunks\n";
  for (const std::string& d : r.dropped) std::cout << "dropped: " << d << '\n';
  for (const std::string& u : r.unverified) std::cout << "kept unverified: " << u << '\n';
  if (!r.stop_reason.empty()) std::cout << "reading stopped: " << r.stop_reason << '\n';
  return gnc::cli::kSuccess;
}

gnc::cli::Registrar reg{"bag", [](CLI::App& app, int& rc) {
  auto args = std::make_shared<BagArgs>();
  CLI::App* bag = app.add_subcommand("bag", "Inspect and repair MCAP recordings");
  bag->require_subcommand(1);
  CLI::App* info = bag->add_subcommand("info", "Print duration, message counts and topics");
  info->add_option("file", args->file, "MCAP file")->required();
  info->callback([args, &rc] { rc = gnc::cli::run_verb("gnc bag info", [&] { return run_info(*args); }); });
  CLI::App* rec =
      bag->add_subcommand("recover", "Rebuild a valid file from the complete chunks of FILE");
  rec->add_option("file", args->file, "MCAP file (e.g. NAME.mcap.tmp after a kill)")->required();
  rec->add_option("--out", args->out, "output (default: NAME.mcap for NAME.mcap.tmp, "
                                      "else NAME.recovered.mcap)");
  rec->callback([args, &rc] { rc = gnc::cli::run_verb("gnc bag recover", [&] { return run_recover(*args); }); });
}};

}  // namespace

#include "gnc/bridge/guest_image.hpp"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace gnc::bridge {

std::string guest_image_dir() {
  if (const char* d = std::getenv("GNC_LEON2_IMAGE_DIR"); d && *d) return d;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "leon2";
  return (self.parent_path().parent_path() / "leon2").string();
}

std::string missing_image_message(const std::string& path) {
  const std::filesystem::path build = std::filesystem::path(path).parent_path().parent_path();
  return "LEON2 guest image missing: " + path +
         "; build the images with scripts/build.sh --leon2 (it installs the SPARC cross compiler, QEMU and "
         "newlib-source first; then `cmake --build " + build.string() + " --target gnc_leon2_guest` rebuilds them, "
         "docs/leon2.md)";
}

GuestCommand guest_command_from_env() {
  const char* m = std::getenv("GNC_LEON2_LINK");
  const std::string s = m ? m : "";
  if (s.empty() || s == "bare") return guest_command(GuestMode::Bare);
  if (s == "user") return guest_command(GuestMode::User);
  if (s.rfind("native:", 0) == 0 && s.size() > 7) {
    GuestCommand c;
    c.mode = GuestMode::Native;
    c.image = s.substr(7);
    return c;
  }
  throw std::invalid_argument("GNC_LEON2_LINK=" + s + ": expected bare, user or native:PROGRAM");
}

GuestCommand guest_command(GuestMode mode) {
  const std::filesystem::path dir = guest_image_dir();
  GuestCommand c;
  c.mode = mode;
  c.image = (dir / (mode == GuestMode::User ? "gnc_guest_user.elf" : "gnc_guest_bare.elf")).string();
  c.rom = (dir / "rom.bin").string();
  return c;
}

}  // namespace gnc::bridge

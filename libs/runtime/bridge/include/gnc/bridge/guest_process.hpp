// Starting the guidance guest:
//  - Bare metal: qemu-system-sparc -M leon3_generic -cpu LEON2 -m RAM with the boot ROM and the
//    image, its UART on a TCP socket chardev (nodelay=on) that connects to a listening socket of
//    this process on 127.0.0.1 (port chosen by the kernel); nothing leaves the loopback.
//  - User mode: qemu-sparc -cpu LEON2 IMAGE over a stdin/stdout pipe pair (the fast variant).
//  - Native: any host program speaking the same frames on stdin/stdout (tests).
// The guest process gets PR_SET_PDEATHSIG, so it never outlives the bridge. A missing QEMU
// throws std::runtime_error naming the Debian package to install.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "gnc/bridge/guest_link.hpp"

namespace gnc::bridge {

enum class GuestMode { Bare, User, Native };

struct GuestCommand {
  GuestMode mode = GuestMode::Bare;
  std::string image;               // the ELF image (bare/user); Native: the program
  std::string rom;                 // bare: the boot ROM (rom.bin)
  int ram_mb = 64;                 // bare: -m (the image uses the first 64 MiB, leon2-bare.ld)
  std::string load_file;           // bare: a file QEMU's loader puts into RAM at load_address
  std::uint32_t load_address = 0;  //   (-device loader,file=...,addr=...,force-raw=on)
  std::vector<std::string> extra;  // appended to the command line (e.g. -plugin ...)
  double connect_timeout_s = 20.0; // bare: QEMU must connect within this time
};

// The command line that start_guest runs (bare: PORT stands for the listening port).
std::vector<std::string> guest_command_line(const GuestCommand& c, int port = 0);

// Throws what start_guest would throw for a missing tool or file, without starting anything.
void check_guest(const GuestCommand& c);

std::unique_ptr<GuestLink> start_guest(const GuestCommand& c);

}  // namespace gnc::bridge

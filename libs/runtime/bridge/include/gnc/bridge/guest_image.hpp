// Where the guest images are and which link a run uses.
//  - Folder: $GNC_LEON2_IMAGE_DIR, else BUILD/leon2 beside BUILD/bin (the folder of the running
//    executable's parent), as written by `scripts/build.sh --leon2` (the CMake target
//    gnc_leon2_guest: scripts/leon2/build-guest.sh and build-guest-bench.sh BUILD/leon2):
//    gnc_guest_bare.elf, gnc_guest_user.elf, rom.bin, gnc_bench_guest_user.elf.
//  - Link: $GNC_LEON2_LINK = bare (default: qemu-system-sparc, UART over loopback TCP), user
//    (qemu-sparc over pipes, the fast variant of the same guest code) or native:PROGRAM (a host
//    build of the guest over pipes: tests of the bridge without QEMU).
#pragma once

#include <string>

#include "gnc/bridge/guest_process.hpp"

namespace gnc::bridge {

std::string guest_image_dir();

// "LEON2 guest image missing: PATH; ..." and the command that builds the images.
std::string missing_image_message(const std::string& path);

// The command for the guest of `mode` (Bare or User); check_guest (guest_process.hpp) then
// names a missing image and the command that builds it.
GuestCommand guest_command(GuestMode mode);

// The guest $GNC_LEON2_LINK asks for; throws std::invalid_argument on an unknown value.
GuestCommand guest_command_from_env();

}  // namespace gnc::bridge

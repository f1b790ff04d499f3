// Points the LEON2 scripts run by the QEMU tests and the benchmark at this build tree's
// run-time and at the shared newlib cache (the same values CTest gives the script tests).
#include <cstdlib>

namespace {
struct Leon2Env {
  Leon2Env() {
    setenv("LEON2_BUILD", LEON2_RT_DIR, 0);
    setenv("LEON2_NEWLIB", LEON2_NEWLIB_DIR, 0);
  }
};
const Leon2Env g_leon2_env;
}  // namespace

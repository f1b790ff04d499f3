// LEON2 demo program (bare metal and user mode): prints every result of the demo workload as
// "name E|L hexbits" (E exact, L libm) and brackets an empty interval plus two workload calls
// with the instruction-counting markers. Ends with "done".
#include <cstdint>
#include <cstdio>

#include "demo_workload.hpp"
#include "leon2_rt.h"

namespace {
void put_line(const leon2demo::Entry &e) {
  char hex[17];
  for (int i = 0; i < 16; i++) hex[i] = "0123456789abcdef"[(e.bits >> (60 - 4 * i)) & 0xf];
  hex[16] = '\0';
  std::printf("%s %c %s\n", e.name, e.kind == leon2demo::Kind::Exact ? 'E' : 'L', hex);
}
}  // namespace

int main() {
  leon2demo::Results r;
  leon2demo::run_all(r);
  leon2_mark_begin();  // empty interval: the marker overhead
  leon2_mark_end();
  volatile double sink = 0.0;
  for (int k = 0; k < 2; k++) {
    leon2_mark_begin();
    sink = sink + leon2demo::workload();
    leon2_mark_end();
  }
  for (int i = 0; i < r.n; i++) put_line(r.entry[i]);
  std::printf("done\n");
  return 0;
}

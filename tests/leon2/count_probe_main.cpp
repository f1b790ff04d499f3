// Runs the count probe (count_probe.S) for 10 and for 110 iterations, each between the
// instruction-counting markers: the plugin's counts must differ by exactly 100 iterations'
// worth of each class.
#include "leon2_rt.h"

extern "C" void leon2_count_probe(int n);

int main() {
  leon2_mark_begin();
  leon2_count_probe(10);
  leon2_mark_end();
  leon2_mark_begin();
  leon2_count_probe(110);
  leon2_mark_end();
  return 0;
}

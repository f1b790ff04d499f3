/* QEMU plugin: counts the SPARC instructions executed between a hit of a begin marker and the
 * next hit of an end marker, by instruction class (sparc_class.h), one record per interval.
 * Arguments: begin=ADDR,end=ADDR (hex guest addresses of the marker functions, from nm),
 * out=FILE (default: QEMU's plugin log, stderr).
 * Output: a header "# icount <class names...>", then one line per interval:
 * "call N total C0 C1 ...". Counts include the marker call overhead (docs/leon2.md). */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qemu-plugin.h"
#include "sparc_class.h"

QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;

typedef struct {
  uint64_t n[SC_COUNT];
} counts_t;

static uint64_t g_begin, g_end;
static counts_t g_now;   /* running counts, updated inline per instruction */
static counts_t g_start; /* snapshot at the last begin marker */
static int g_open;       /* inside an interval */
static counts_t *g_calls;
static size_t g_ncalls, g_cap;
static char *g_out;

static void on_begin(unsigned int vcpu, void *udata) {
  (void)vcpu;
  (void)udata;
  g_start = g_now;
  g_open = 1;
}

static void on_end(unsigned int vcpu, void *udata) {
  (void)vcpu;
  (void)udata;
  if (!g_open) return;
  g_open = 0;
  if (g_ncalls == g_cap) {
    g_cap = g_cap ? 2 * g_cap : 1024;
    g_calls = realloc(g_calls, g_cap * sizeof *g_calls);
    if (!g_calls) abort();
  }
  for (int c = 0; c < SC_COUNT; c++) g_calls[g_ncalls].n[c] = g_now.n[c] - g_start.n[c];
  g_ncalls++;
}

static void on_tb_trans(qemu_plugin_id_t id, struct qemu_plugin_tb *tb) {
  (void)id;
  size_t n = qemu_plugin_tb_n_insns(tb);
  for (size_t i = 0; i < n; i++) {
    struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
    uint64_t pc = qemu_plugin_insn_vaddr(insn);
    const uint8_t *b = qemu_plugin_insn_data(insn);
    uint32_t w = (uint32_t)b[0] << 24 | (uint32_t)b[1] << 16 | (uint32_t)b[2] << 8 | b[3]; /* big endian */
    /* The marker callbacks go first, so a marker's own instruction counts after the snapshot. */
    if (pc == g_begin) qemu_plugin_register_vcpu_insn_exec_cb(insn, on_begin, QEMU_PLUGIN_CB_NO_REGS, NULL);
    if (pc == g_end) qemu_plugin_register_vcpu_insn_exec_cb(insn, on_end, QEMU_PLUGIN_CB_NO_REGS, NULL);
    qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &g_now.n[sparc_classify(w)], 1);
  }
}

static void on_plugin_exit(qemu_plugin_id_t id, void *udata) {
  (void)id;
  (void)udata;
  FILE *f = g_out ? fopen(g_out, "w") : NULL;
  char line[64 + 24 * SC_COUNT];
  int len = snprintf(line, sizeof line, "# icount call total");
  for (int c = 0; c < SC_COUNT; c++) len += snprintf(line + len, sizeof line - len, " %s", sparc_class_names[c]);
  snprintf(line + len, sizeof line - len, "\n");
  if (f) fputs(line, f); else qemu_plugin_outs(line);
  for (size_t k = 0; k < g_ncalls; k++) {
    uint64_t total = 0;
    for (int c = 0; c < SC_COUNT; c++) total += g_calls[k].n[c];
    len = snprintf(line, sizeof line, "call %zu %" PRIu64, k, total);
    for (int c = 0; c < SC_COUNT; c++) len += snprintf(line + len, sizeof line - len, " %" PRIu64, g_calls[k].n[c]);
    snprintf(line + len, sizeof line - len, "\n");
    if (f) fputs(line, f); else qemu_plugin_outs(line);
  }
  if (f) fclose(f);
  else if (g_out) fprintf(stderr, "leon2-icount: cannot write %s\n", g_out);
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info, int argc, char **argv) {
  (void)info;
  int have_begin = 0, have_end = 0;
  for (int i = 0; i < argc; i++) {
    const char *a = argv[i];
    if (strncmp(a, "begin=", 6) == 0) { g_begin = strtoull(a + 6, NULL, 16); have_begin = 1; }
    else if (strncmp(a, "end=", 4) == 0) { g_end = strtoull(a + 4, NULL, 16); have_end = 1; }
    else if (strncmp(a, "out=", 4) == 0) { g_out = strdup(a + 4); }
    else { fprintf(stderr, "leon2-icount: unknown argument '%s' (begin=HEX,end=HEX,out=FILE)\n", a); return -1; }
  }
  if (!have_begin || !have_end) {
    fprintf(stderr, "leon2-icount: begin=HEX and end=HEX (marker addresses) are required\n");
    return -1;
  }
  qemu_plugin_register_vcpu_tb_trans_cb(id, on_tb_trans);
  qemu_plugin_register_atexit_cb(id, on_plugin_exit, NULL);
  return 0;
}

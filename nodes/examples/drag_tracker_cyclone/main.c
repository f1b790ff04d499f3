/* An external drag tracker in C on Eclipse Cyclone DDS, built on nothing of this project but the
 * types Cyclone's idlc generates from idl/ (docs/topics.md, "Writing your own node"). It joins a
 * launch started with `gnc launch SCENARIO --external drag_tracking` in the drag-tracking role
 * and flies the open-loop bank law of the scenario key guidance.open_loop.bank_deg: a constant
 * bank, or [time_s, bank_deg] points linearly interpolated in NavEstimate.time_s and held beyond
 * its ends. The same law flown in-process (trajectory_update.mode open_loop) gives a byte-equal
 * trajectory.csv (tests/nodes/examples).
 *
 *   gnc-example-drag-tracker-cyclone --domain D --user-data TEXT (--bank-deg B | --schedule T:B,T:B,...)
 *       [--every N] [--timeout S]
 *
 * --user-data: what gnc launch printed ("gnc-external/1;id=...;roles=drag_tracking"); --every: a
 * command every N ticks, held in between. Cyclone DDS 0.10 binds its sockets to 0.0.0.0: run it
 * where only loopback exists (a network namespace), with a CYCLONEDDS_URI that names 127.0.0.1 as
 * interface and peer and turns multicast off (docs/topics.md).
 * Exit: 0 after the RunResult, 1 a DDS error, 2 bad arguments, 3 nothing arrived for --timeout s. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "BankCommand.h"
#include "NavEstimate.h"
#include "NodeStatus.h"
#include "ReferenceTrajectory.h"
#include "RunResult.h"
#include "Tick.h"

#define MAX_POINTS 256
#define PENDING 64 /* ticks and estimates that may arrive ahead of the next command */

static const double kDegToRad = 3.14159265358979323846 / 180.0;

struct options {
  int domain;
  const char *user_data;
  double time_s[MAX_POINTS], bank_deg[MAX_POINTS]; /* one point: a constant bank */
  int points;
  unsigned every;
  double timeout_s;
};

static void usage(const char *why) {
  fprintf(stderr,
          "gnc-example-drag-tracker-cyclone: %s\n"
          "usage: gnc-example-drag-tracker-cyclone --domain D --user-data TEXT (--bank-deg B | --schedule T:B,...)\n"
          "       [--every N] [--timeout S]\n",
          why);
  exit(2);
}

static double number(const char *text) {
  char *end = NULL;
  const double v = strtod(text, &end);
  if (*text == '\0' || *end != '\0' || !isfinite(v)) usage("not a number");
  return v;
}

static void parse_schedule(struct options *o, const char *text) {
  char *copy = strdup(text), *save = NULL;
  o->points = 0;
  for (char *p = strtok_r(copy, ",", &save); p != NULL; p = strtok_r(NULL, ",", &save)) {
    char *colon = strchr(p, ':');
    if (colon == NULL || o->points == MAX_POINTS) usage("--schedule: expected up to 256 TIME_S:BANK_DEG points");
    *colon = '\0';
    o->time_s[o->points] = number(p);
    o->bank_deg[o->points] = number(colon + 1);
    if (o->points > 0 && !(o->time_s[o->points] > o->time_s[o->points - 1])) usage("--schedule: times must increase");
    ++o->points;
  }
  free(copy);
}

static struct options parse(int argc, char **argv) {
  struct options o = {-1, NULL, {0.0}, {0.0}, 0, 1, 30.0};
  for (int i = 1; i < argc; i += 2) {
    if (i + 1 >= argc) usage("an option needs a value");
    const char *a = argv[i], *v = argv[i + 1];
    if (strcmp(a, "--domain") == 0) o.domain = (int)number(v);
    else if (strcmp(a, "--user-data") == 0) o.user_data = v;
    else if (strcmp(a, "--bank-deg") == 0) o.points = 1, o.time_s[0] = 0.0, o.bank_deg[0] = number(v);
    else if (strcmp(a, "--schedule") == 0) parse_schedule(&o, v);
    else if (strcmp(a, "--every") == 0) o.every = (unsigned)number(v);
    else if (strcmp(a, "--timeout") == 0) o.timeout_s = number(v);
    else usage("unknown option");
  }
  if (o.domain < 0 || o.domain > 232) usage("--domain must be 0..232");
  if (o.user_data == NULL || *o.user_data == '\0') usage("--user-data is required (gnc launch prints it)");
  if (o.points == 0) usage("--bank-deg or --schedule is required");
  if (o.every == 0 || !(o.timeout_s > 0.0)) usage("--every and --timeout must be positive");
  return o;
}

/* The law: guidance.open_loop.bank_deg at time t [deg]. */
static double bank_deg(const struct options *o, double t) {
  if (o->points == 1 || t <= o->time_s[0]) return o->bank_deg[0];
  if (t >= o->time_s[o->points - 1]) return o->bank_deg[o->points - 1];
  int i = 1;
  while (o->time_s[i] < t) ++i;
  const double w = (t - o->time_s[i - 1]) / (o->time_s[i] - o->time_s[i - 1]);
  return o->bank_deg[i - 1] + w * (o->bank_deg[i] - o->bank_deg[i - 1]);
}

static void check(dds_return_t rc, const char *what) {
  if (rc >= 0) return;
  fprintf(stderr, "gnc-example-drag-tracker-cyclone: %s: %s\n", what, dds_strretcode(rc));
  exit(1);
}

/* The QoS of docs/topics.md: RELIABLE; streams VOLATILE KEEP_ALL, references, statuses and
 * results TRANSIENT_LOCAL KEEP_LAST; plain CDR (XCDR1), which is what Fast DDS writes and reads. */
static dds_qos_t *topic_qos(int stream, int32_t depth, double timeout_s) {
  dds_qos_t *q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, (dds_duration_t)(timeout_s * 1e9));
  dds_qset_durability(q, stream ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(q, stream ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST, depth);
  dds_qset_resource_limits(q, depth, 1, depth);
  const dds_data_representation_id_t xcdr1[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(q, 1, xcdr1);
  return q;
}

static dds_entity_t endpoint(dds_entity_t pp, const dds_topic_descriptor_t *type, const char *name, int writer,
                             int stream, int32_t depth, double timeout_s) {
  const dds_entity_t topic = dds_create_topic(pp, type, name, NULL, NULL);
  check(topic, name);
  dds_qos_t *q = topic_qos(stream, depth, timeout_s);
  const dds_entity_t e = writer ? dds_create_writer(pp, topic, q, NULL) : dds_create_reader(pp, topic, q, NULL);
  dds_delete_qos(q);
  check(e, name);
  return e;
}

static int matched(dds_entity_t e, int writer) {
  if (writer) {
    dds_publication_matched_status_t s;
    check(dds_get_publication_matched_status(e, &s), "matched status");
    return s.current_count > 0;
  }
  dds_subscription_matched_status_t s;
  check(dds_get_subscription_matched_status(e, &s), "matched status");
  return s.current_count > 0;
}

int main(int argc, char **argv) {
  const struct options o = parse(argc, argv);
  dds_qos_t *pq = dds_create_qos();
  dds_qset_userdata(pq, o.user_data, strlen(o.user_data));
  dds_qset_entity_name(pq, "gnc-example-drag-tracker-cyclone");
  const dds_entity_t pp = dds_create_participant((dds_domainid_t)o.domain, pq, NULL);
  dds_delete_qos(pq);
  check(pp, "participant");
  const dds_entity_t tick = endpoint(pp, &gnc_idl_Tick_desc, "gnc/tick", 0, 1, 10000, o.timeout_s);
  const dds_entity_t nav = endpoint(pp, &gnc_idl_NavEstimate_desc, "gnc/nav_estimate", 0, 1, 10000, o.timeout_s);
  const dds_entity_t refs =
      endpoint(pp, &gnc_idl_ReferenceTrajectory_desc, "gnc/reference_trajectory", 0, 0, 1000, o.timeout_s);
  const dds_entity_t result = endpoint(pp, &gnc_idl_RunResult_desc, "gnc/run_result", 0, 0, 16, o.timeout_s);
  const dds_entity_t command = endpoint(pp, &gnc_idl_BankCommand_desc, "gnc/bank_command", 1, 1, 10000, o.timeout_s);
  const dds_entity_t status = endpoint(pp, &gnc_idl_NodeStatus_desc, "gnc/node_status", 1, 0, 100, o.timeout_s);

  /* Ready only once every peer endpoint is matched: a sample on a volatile topic written before
   * its reader matched never reaches it. */
  const dds_time_t start = dds_time();
  while (!(matched(tick, 0) && matched(nav, 0) && matched(refs, 0) && matched(result, 0) && matched(command, 1) &&
           matched(status, 1))) {
    if ((double)(dds_time() - start) > o.timeout_s * 1e9) {
      fprintf(stderr, "gnc-example-drag-tracker-cyclone: the launch's endpoints did not match within %g s\n",
              o.timeout_s);
      dds_delete(pp);
      return 3;
    }
    dds_sleepfor(DDS_MSECS(5));
  }
  gnc_idl_NodeStatus ready = {gnc_idl_NODE_ID_DRAG_TRACKING, gnc_idl_NODE_STATE_READY, 0, 0, ""};
  check(dds_write(status, &ready), "write NodeStatus");

  /* The lockstep (docs/topics.md): exactly one BankCommand for tick k, after Tick k and
   * NavEstimate k; stop on the RunResult (or the final Tick). */
  gnc_idl_Tick ticks[PENDING];
  gnc_idl_NavEstimate navs[PENDING];
  int have_tick[PENDING] = {0}, have_nav[PENDING] = {0};
  gnc_idl_BankCommand held;
  memset(&held, 0, sizeof held);
  uint32_t next = 0;
  int code = -1;
  dds_time_t last = dds_time();
  while (code < 0) {
    int got = 0;
    gnc_idl_Tick t;
    void *tp = &t;
    dds_sample_info_t info;
    while (dds_take(tick, &tp, &info, 1, 1) > 0) {
      if (!info.valid_data) continue;
      got = 1;
      if (t.final) code = 0;
      else if (t.tick_number - next < PENDING) ticks[t.tick_number % PENDING] = t, have_tick[t.tick_number % PENDING] = 1;
    }
    gnc_idl_NavEstimate n;
    void *np = &n;
    while (dds_take(nav, &np, &info, 1, 1) > 0) {
      if (!info.valid_data) continue;
      got = 1;
      if (n.tick - next < PENDING) navs[n.tick % PENDING] = n, have_nav[n.tick % PENDING] = 1;
    }
    void *rp = NULL; /* loaned: the result holds a string */
    const dds_return_t nr = dds_take(result, &rp, &info, 1, 1);
    if (nr > 0) {
      if (info.valid_data) code = 0;
      dds_return_loan(result, &rp, nr);
    }
    while (code < 0 && have_tick[next % PENDING] && have_nav[next % PENDING]) {
      const unsigned slot = next % PENDING;
      gnc_idl_BankCommand c = held;
      if (next % o.every == 0) {
        memset(&c, 0, sizeof c);
        c.bank_cmd_rad = bank_deg(&o, navs[slot].time_s) * kDegToRad;
      }
      c.tick = next;
      c.time_s = ticks[slot].time_s;
      held = c;
      check(dds_write(command, &c), "write BankCommand");
      have_tick[slot] = have_nav[slot] = 0;
      ++next;
    }
    if (got) last = dds_time();
    if (code < 0 && (double)(dds_time() - last) > o.timeout_s * 1e9) {
      fprintf(stderr, "gnc-example-drag-tracker-cyclone: nothing arrived for %g s, waiting for tick %u\n", o.timeout_s,
              next);
      code = 3;
    }
    if (code < 0 && !got) dds_sleepfor(DDS_MSECS(1));
  }
  /* Every command acknowledged before the participant goes. */
  dds_wait_for_acks(command, DDS_SECS(5));
  dds_delete(pp);
  return code;
}

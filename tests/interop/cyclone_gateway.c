/* A gateway of another DDS vendor, Cyclone DDS (Debian's cyclonedds-dev),
 * built from radbias's own IDL by Cyclone's idlc: it publishes radar sites on
 * radbias/sites and plots on radbias/plots (one a sample) or
 * radbias/plot_batches (--batch N: up to N plots of a radar a sample), with
 * the QoS of deploy/radbias-qos.xml set by hand, as a foreign gateway would.
 * The plots come from a plots CSV (interfaces.md section 2: time_s, radar_id,
 * target_id, range_m, elevation_rad, azimuth_rad[, altitude_m], an empty
 * field none), numbered per radar from 0; the sites from a text file of one
 * radar a line (# comments):
 *
 *   radar_id lat_deg lon_deg height_m sigma_range_m sigma_elevation_rad
 *   sigma_azimuth_rad scan_period_s [name]
 *
 * with sigma_elevation_rad nan for a 2D radar. With --adsb it also publishes
 * the ADS-B reports of an ADS-B CSV (interfaces.md section 4) on
 * radbias/adsb, each before the first plot of a later time (stamped as the
 * plots are). It waits until --wait-readers readers of every topic have
 * matched, sends the plots at --rate plots per second of wall clock (0: as
 * fast as the readers take them) and the sites before the first plot, or
 * --sites-delay-s after it. Time stamps are the file's seconds
 * (--time-origin file), or shifted so that the first plot is now
 * (--time-origin now). It exits 0 once everything was sent and acknowledged;
 * 1 on bad usage or input (FILE:LINE), 2 when no reader matched within
 * --wait-timeout-s, 3 when a write failed, 4 when the plots (or the ADS-B
 * reports) were not acknowledged within 10 s. The network it uses is the
 * CYCLONEDDS_URI of its environment. The cold-start tests
 * (tests/service/cold_start_dds_test.cpp) and the ADS-B interop test
 * (tests/service/interop_adsb_test.cpp) run it against radbias-service.
 *
 *   radbias_cyclone_gateway --domain N --sites SITES.txt --plots PLOTS.csv
 *       [--rate PLOTS_PER_S] [--batch N] [--batch-span-s S] [--sites-delay-s S]
 *       [--time-origin file|now] [--wait-readers N] [--wait-timeout-s S]
 *       [--linger-s S] [--adsb ADSB.csv]
 */
#include <getopt.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "radbias_types.h"

#define MAX_RADARS 1024
#define MAX_BATCH 512 /* sequence<RadarPlot, 512> of the IDL */

struct options {
  int domain;
  const char* sites_path;
  const char* plots_path;
  double rate; /* plots per second of wall clock; 0: as fast as acknowledged */
  int batch;   /* 0: radbias/plots */
  double batch_span_s;
  double sites_delay_s; /* < 0: before the first plot */
  int time_origin_now;
  int wait_readers;
  double wait_timeout_s;
  double linger_s;
  const char* adsb_path; /* NULL: no ADS-B */
};

/* A plot and its file time, for the batches' span. */
struct plot_row {
  radbias_RadarPlot plot;
  double time_s;
};

/* An ADS-B report and its file time, which orders it among the plots. */
struct adsb_row {
  radbias_AdsbTargetReport report;
  double time_s;
};

/* The batch of one radar being filled. */
struct pending_batch {
  radbias_RadarPlotBatch sample;
  radbias_RadarPlot plots[MAX_BATCH];
};

static struct pending_batch batches[MAX_RADARS];
static int batch_count = 0;
static int plots_waiting = 0;       /* in batches[] */
static double oldest_waiting_s = 0; /* file time of the oldest of them */
static uint64_t batches_written = 0;
static uint64_t write_retries = 0;

static int64_t monotonic_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

static int64_t wall_ns(void) {
  struct timespec t;
  clock_gettime(CLOCK_REALTIME, &t);
  return (int64_t)t.tv_sec * 1000000000 + t.tv_nsec;
}

static void sleep_until(int64_t monotonic_deadline_ns) {
  struct timespec t = {(time_t)(monotonic_deadline_ns / 1000000000),
                       (long)(monotonic_deadline_ns % 1000000000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, NULL) != 0) {
  }
}

/* The next comma-separated field of *cursor as a double: NaN when empty,
 * 0 (and *ok cleared) when it is not a number. */
static double next_field(char** cursor, int* ok) {
  char* field = *cursor;
  char* comma = strchr(field, ',');
  if (comma != NULL) {
    *comma = '\0';
    *cursor = comma + 1;
  } else {
    *cursor = field + strlen(field);
  }
  field[strcspn(field, "\r\n")] = '\0';
  if (field[0] == '\0') return NAN;
  char* end = NULL;
  const double value = strtod(field, &end);
  if (end == field || *end != '\0') *ok = 0;
  return value;
}

/* Opens a CSV whose header line must begin with `header`, the header line
 * left in line[size]; NULL after a message naming the file. */
static FILE* open_csv(const char* path, const char* header, char* line, int size) {
  FILE* in = fopen(path, "r");
  if (in == NULL) {
    fprintf(stderr, "cyclone gateway: cannot open %s\n", path);
    return NULL;
  }
  if (fgets(line, size, in) == NULL || strncmp(line, header, strlen(header)) != 0) {
    fprintf(stderr, "cyclone gateway: %s:1: the header must begin %s\n", path, header);
    fclose(in);
    return NULL;
  }
  return in;
}

/* The plots of the CSV, in file order, into *rows (malloc'd); their count,
 * or -1 after a message naming the file and line. */
static long read_plots(const char* path, struct plot_row** rows) {
  static const char header[] = "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad";
  char line[1024];
  FILE* in = open_csv(path, header, line, (int)sizeof line);
  if (in == NULL) return -1;
  const int has_altitude = strncmp(line + strlen(header), ",altitude_m", 11) == 0;
  long count = 0, capacity = 4096, number = 1;
  *rows = malloc((size_t)capacity * sizeof **rows);
  while (fgets(line, sizeof line, in) != NULL) {
    ++number;
    if (line[0] == '\n' || line[0] == '\0') continue;
    if (count == capacity) {
      capacity *= 2;
      *rows = realloc(*rows, (size_t)capacity * sizeof **rows);
    }
    int ok = 1;
    char* cursor = line;
    struct plot_row* row = &(*rows)[count];
    row->time_s = next_field(&cursor, &ok);
    const double radar_id = next_field(&cursor, &ok);
    const double target_id = next_field(&cursor, &ok);
    row->plot.range_m = next_field(&cursor, &ok);
    row->plot.elevation_rad = next_field(&cursor, &ok);
    row->plot.azimuth_rad = next_field(&cursor, &ok);
    row->plot.altitude_m = has_altitude ? next_field(&cursor, &ok) : NAN;
    if (!ok || !isfinite(row->time_s) || !(radar_id >= 1 && radar_id <= 65535) ||
        !(target_id >= 0 && target_id <= 4294967295.0)) {
      fprintf(stderr, "cyclone gateway: %s:%ld: not a plot\n", path, number);
      fclose(in);
      return -1;
    }
    row->plot.radar_id = (uint16_t)radar_id;
    row->plot.target_address = (uint32_t)target_id;
    row->plot.time_ns = llround(row->time_s * 1e9);
    ++count;
  }
  fclose(in);
  return count;
}

/* The ADS-B reports of an ADS-B CSV, in file order, into *rows (malloc'd);
 * their count, or -1 after a message naming the file and line. */
static long read_adsb(const char* path, struct adsb_row** rows) {
  static const char header[] =
      "time_s,address,source_id,lat_deg,lon_deg,height_m,pressure_altitude_m,nacp,nic,east_mps,"
      "north_mps,up_mps";
  char line[1024];
  FILE* in = open_csv(path, header, line, (int)sizeof line);
  if (in == NULL) return -1;
  long count = 0, capacity = 4096, number = 1;
  *rows = malloc((size_t)capacity * sizeof **rows);
  while (fgets(line, sizeof line, in) != NULL) {
    ++number;
    if (line[0] == '\n' || line[0] == '\0') continue;
    if (count == capacity) {
      capacity *= 2;
      *rows = realloc(*rows, (size_t)capacity * sizeof **rows);
    }
    int ok = 1;
    char* cursor = line;
    radbias_AdsbTargetReport* r = &(*rows)[count].report;
    const double time_s = next_field(&cursor, &ok);
    const double address = next_field(&cursor, &ok);
    const double source_id = next_field(&cursor, &ok);
    r->latitude_deg = next_field(&cursor, &ok);
    r->longitude_deg = next_field(&cursor, &ok);
    r->height_m = next_field(&cursor, &ok);
    r->pressure_altitude_m = next_field(&cursor, &ok);
    const double nacp = next_field(&cursor, &ok);
    const double nic = next_field(&cursor, &ok);
    r->east_mps = next_field(&cursor, &ok);
    r->north_mps = next_field(&cursor, &ok);
    r->up_mps = next_field(&cursor, &ok);
    if (!ok || !isfinite(time_s) || !(address >= 0 && address < 16777216.0) ||
        !(source_id >= 0 && source_id <= 65535) || !(isnan(nacp) || (nacp >= 0 && nacp <= 11)) ||
        !(isnan(nic) || (nic >= 0 && nic <= 11))) {
      fprintf(stderr, "cyclone gateway: %s:%ld: not an ADS-B report\n", path, number);
      fclose(in);
      return -1;
    }
    r->address = (uint32_t)address;
    r->source_id = (uint16_t)source_id;
    r->nacp = isnan(nacp) ? -1 : (int16_t)nacp;
    r->nic = isnan(nic) ? -1 : (int16_t)nic;
    r->time_ns = llround(time_s * 1e9);
    (*rows)[count].time_s = time_s;
    ++count;
  }
  fclose(in);
  return count;
}

/* The sites of the text file into sites[] (at most MAX_RADARS); their count,
 * or -1 after a message naming the file and line. */
static int read_sites(const char* path, radbias_RadarSite* sites) {
  FILE* in = fopen(path, "r");
  if (in == NULL) {
    fprintf(stderr, "cyclone gateway: cannot open %s\n", path);
    return -1;
  }
  char line[512];
  int count = 0, number = 0;
  while (fgets(line, sizeof line, in) != NULL) {
    ++number;
    line[strcspn(line, "#\r\n")] = '\0';
    if (strspn(line, " \t") == strlen(line)) continue;
    radbias_RadarSite* s = &sites[count];
    memset(s, 0, sizeof *s);
    unsigned id = 0;
    int used = 0;
    if (count == MAX_RADARS ||
        sscanf(line, "%u %lf %lf %lf %lf %lf %lf %lf %n", &id, &s->latitude_deg, &s->longitude_deg,
               &s->height_m, &s->sigma_range_m, &s->sigma_elevation_rad, &s->sigma_azimuth_rad,
               &s->scan_period_s, &used) < 8 ||
        id < 1 || id > 65535) {
      fprintf(stderr, "cyclone gateway: %s:%d: not a site\n", path, number);
      fclose(in);
      return -1;
    }
    s->radar_id = (uint16_t)id;
    snprintf(s->name, sizeof s->name, "%s", line + used);
    ++count;
  }
  fclose(in);
  return count;
}

/* Writes a sample, retrying while the writer's history is full (write times
 * out after max_blocking_time while the readers have not acknowledged) for
 * at most 10 s. */
static int write_sample(dds_entity_t writer, const void* sample) {
  const int64_t deadline = monotonic_ns() + DDS_SECS(10);
  for (;;) {
    const dds_return_t code = dds_write(writer, sample);
    if (code == DDS_RETCODE_OK) return 1;
    if (code != DDS_RETCODE_TIMEOUT || monotonic_ns() >= deadline) {
      fprintf(stderr, "cyclone gateway: write failed: %s\n", dds_strretcode(code));
      return 0;
    }
    ++write_retries;
  }
}

static int flush_batches(dds_entity_t writer) {
  for (int i = 0; i < batch_count; ++i) {
    if (batches[i].sample.plots._length == 0) continue;
    if (!write_sample(writer, &batches[i].sample)) return 0;
    plots_waiting -= (int)batches[i].sample.plots._length;
    batches[i].sample.plots._length = 0;
    ++batches_written;
  }
  return 1;
}

/* Adds a plot to its radar's batch. A batch is written when full; every
 * batch when a plot comes more than span_s (file time) after the oldest
 * waiting: the service orders plots over a reorder window (2 s), and batches
 * that spanned more would reach it out of that order. */
static int add_to_batch(dds_entity_t writer, const struct plot_row* row, const struct options* o) {
  if (plots_waiting > 0 && row->time_s - oldest_waiting_s > o->batch_span_s) {
    if (!flush_batches(writer)) return 0;
  }
  if (plots_waiting == 0) oldest_waiting_s = row->time_s;
  int i = 0;
  while (i < batch_count && batches[i].sample.radar_id != row->plot.radar_id) ++i;
  if (i == batch_count) {
    if (batch_count == MAX_RADARS) {
      fprintf(stderr, "cyclone gateway: more than %d radars\n", MAX_RADARS);
      return 0;
    }
    ++batch_count;
    batches[i].sample.radar_id = row->plot.radar_id;
    batches[i].sample.plots._buffer = batches[i].plots;
    batches[i].sample.plots._maximum = MAX_BATCH;
    batches[i].sample.plots._length = 0;
    batches[i].sample.plots._release = false;
  }
  dds_sequence_radbias_RadarPlot* plots = &batches[i].sample.plots;
  plots->_buffer[plots->_length++] = row->plot;
  ++plots_waiting;
  if ((int)plots->_length < o->batch) return 1;
  if (!write_sample(writer, &batches[i].sample)) return 0;
  plots_waiting -= (int)plots->_length;
  plots->_length = 0;
  ++batches_written;
  return 1;
}

static int write_sites(dds_entity_t writer, const radbias_RadarSite* sites, int count) {
  for (int i = 0; i < count; ++i) {
    if (!write_sample(writer, &sites[i])) return 0;
  }
  return 1;
}

/* Waits until `writer` has matched `readers` readers; 0 at the deadline. */
static int wait_for_readers(dds_entity_t writer, int readers, int64_t deadline_ns) {
  for (;;) {
    dds_publication_matched_status_t matched;
    if (dds_get_publication_matched_status(writer, &matched) == DDS_RETCODE_OK &&
        (int)matched.current_count >= readers) {
      return 1;
    }
    if (monotonic_ns() >= deadline_ns) return 0;
    dds_sleepfor(DDS_MSECS(10));
  }
}

/* The profiles of deploy/radbias-qos.xml in Cyclone's terms: reliable (what
 * a reliable reader matches), the durability of each topic (a
 * transient-local reader matches a transient-local writer only). */
static dds_qos_t* sites_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  dds_qset_resource_limits(qos, 1024, 1024, 1);
  /* What a late joiner gets of a transient-local writer: the last site of
   * each radar. */
  dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, 1, 1024, 1024, 1);
  return qos;
}

/* The plots writer is KEEP_ALL on both topics, where the profile of
 * radbias/plots says keep-last 1000 (history is no part of matching): a
 * Cyclone 0.10 KEEP_LAST writer never waits for its readers, it drops what
 * falls out of its history, and dds_wait_for_acks solicits no
 * acknowledgement (radbias-replay's wait every 900 plots costs the next
 * heartbeat, 30-150 ms, here). A KEEP_ALL writer waits in write() while too
 * much is unacknowledged (Cyclone's WhcHigh, in bytes; it ignores a
 * writer's resource limits), with heartbeats sent faster as it fills: no
 * plot lost, at the speed of the readers. */
static dds_qos_t* plots_qos(void) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  return qos;
}

static void usage(const char* program) {
  fprintf(stderr,
          "usage: %s --domain N --sites SITES.txt --plots PLOTS.csv [--rate PLOTS_PER_S]\n"
          "       [--batch N] [--batch-span-s S] [--sites-delay-s S] [--time-origin file|now]\n"
          "       [--wait-readers N] [--wait-timeout-s S] [--linger-s S] [--adsb ADSB.csv]\n",
          program);
}

static int parse_options(int argc, char** argv, struct options* o) {
  static const struct option long_options[] = {{"domain", required_argument, NULL, 'd'},
                                               {"sites", required_argument, NULL, 's'},
                                               {"plots", required_argument, NULL, 'p'},
                                               {"rate", required_argument, NULL, 'r'},
                                               {"batch", required_argument, NULL, 'b'},
                                               {"batch-span-s", required_argument, NULL, 'S'},
                                               {"sites-delay-s", required_argument, NULL, 'D'},
                                               {"time-origin", required_argument, NULL, 't'},
                                               {"wait-readers", required_argument, NULL, 'w'},
                                               {"wait-timeout-s", required_argument, NULL, 'W'},
                                               {"linger-s", required_argument, NULL, 'l'},
                                               {"adsb", required_argument, NULL, 'a'},
                                               {NULL, 0, NULL, 0}};
  *o = (struct options){.domain = -1,
                        .batch_span_s = 0.5,
                        .sites_delay_s = -1.0,
                        .wait_readers = 1,
                        .wait_timeout_s = 20.0,
                        .linger_s = 1.0};
  int c;
  while ((c = getopt_long(argc, argv, "", long_options, NULL)) != -1) {
    switch (c) {
      case 'd':
        o->domain = atoi(optarg);
        break;
      case 's':
        o->sites_path = optarg;
        break;
      case 'p':
        o->plots_path = optarg;
        break;
      case 'r':
        o->rate = atof(optarg);
        break;
      case 'b':
        o->batch = atoi(optarg);
        break;
      case 'S':
        o->batch_span_s = atof(optarg);
        break;
      case 'D':
        o->sites_delay_s = atof(optarg);
        break;
      case 't':
        if (strcmp(optarg, "now") != 0 && strcmp(optarg, "file") != 0) return 0;
        o->time_origin_now = strcmp(optarg, "now") == 0;
        break;
      case 'w':
        o->wait_readers = atoi(optarg);
        break;
      case 'W':
        o->wait_timeout_s = atof(optarg);
        break;
      case 'l':
        o->linger_s = atof(optarg);
        break;
      case 'a':
        o->adsb_path = optarg;
        break;
      default:
        return 0;
    }
  }
  return optind == argc && o->domain >= 0 && o->domain <= 232 && o->sites_path != NULL &&
         o->plots_path != NULL && o->rate >= 0 && o->batch >= 0 && o->batch <= MAX_BATCH &&
         o->batch_span_s > 0 && o->wait_readers >= 0;
}

int main(int argc, char** argv) {
  struct options o;
  if (!parse_options(argc, argv, &o)) {
    usage(argv[0]);
    return 1;
  }
  static radbias_RadarSite sites[MAX_RADARS];
  const int site_count = read_sites(o.sites_path, sites);
  struct plot_row* rows = NULL;
  const long plot_count = read_plots(o.plots_path, &rows);
  struct adsb_row* adsb = NULL;
  const long adsb_count = o.adsb_path != NULL ? read_adsb(o.adsb_path, &adsb) : 0;
  if (site_count < 0 || plot_count < 0 || adsb_count < 0) return 1;
  if (plot_count == 0) {
    fprintf(stderr, "cyclone gateway: no plots in %s\n", o.plots_path);
    return 1;
  }
  static uint64_t next_sequence[65536];
  for (long i = 0; i < plot_count; ++i) {
    rows[i].plot.sequence_number = next_sequence[rows[i].plot.radar_id]++;
  }

  const dds_entity_t participant = dds_create_participant((dds_domainid_t)o.domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone gateway: cannot create a participant: %s\n",
            dds_strretcode(-participant));
    return 1;
  }
  const int batched = o.batch > 0;
  const dds_entity_t site_topic =
      dds_create_topic(participant, &radbias_RadarSite_desc, "radbias/sites", NULL, NULL);
  const dds_entity_t plot_topic =
      batched ? dds_create_topic(participant, &radbias_RadarPlotBatch_desc, "radbias/plot_batches",
                                 NULL, NULL)
              : dds_create_topic(participant, &radbias_RadarPlot_desc, "radbias/plots", NULL, NULL);
  dds_qos_t* site_qos = sites_qos();
  dds_qos_t* plot_qos = plots_qos();
  const dds_entity_t site_writer = dds_create_writer(participant, site_topic, site_qos, NULL);
  const dds_entity_t plot_writer = dds_create_writer(participant, plot_topic, plot_qos, NULL);
  /* radbias/adsb on the plots' terms (reliable, volatile, KEEP_ALL): the
   * profile's keep-last 16 is no part of matching, and a KEEP_ALL writer
   * loses nothing. */
  dds_entity_t adsb_topic = 0;
  dds_entity_t adsb_writer = 0;
  if (adsb_count > 0) {
    adsb_topic =
        dds_create_topic(participant, &radbias_AdsbTargetReport_desc, "radbias/adsb", NULL, NULL);
    adsb_writer = dds_create_writer(participant, adsb_topic, plot_qos, NULL);
  }
  dds_delete_qos(site_qos);
  dds_delete_qos(plot_qos);
  if (site_topic < 0 || plot_topic < 0 || site_writer < 0 || plot_writer < 0 || adsb_topic < 0 ||
      adsb_writer < 0) {
    fprintf(stderr, "cyclone gateway: cannot create the topics and writers\n");
    return 1;
  }
  const char* plot_topic_name = batched ? "radbias/plot_batches" : "radbias/plots";

  const int64_t wait_deadline = monotonic_ns() + (int64_t)(o.wait_timeout_s * 1e9);
  if (o.wait_readers > 0 &&
      (!wait_for_readers(plot_writer, o.wait_readers, wait_deadline) ||
       !wait_for_readers(site_writer, o.wait_readers, wait_deadline) ||
       (adsb_writer > 0 && !wait_for_readers(adsb_writer, o.wait_readers, wait_deadline)))) {
    fprintf(stderr,
            "cyclone gateway: no %d reader(s) of %s, radbias/sites%s matched within %.1f s on "
            "domain %d\n",
            o.wait_readers, plot_topic_name, adsb_writer > 0 ? " and radbias/adsb" : "",
            o.wait_timeout_s, o.domain);
    return 2;
  }
  /* A plot of a radar whose site has not arrived is rejected: the sites go
   * first and are acknowledged before the first plot. They are written only
   * now that the readers have matched: Cyclone 0.10 counts a reader that
   * matches as having acknowledged all the writer held before (its
   * transient-local history still reaches it, later), so a wait for
   * acknowledgements of sites written before the match returns at once. */
  const int sites_first = o.sites_delay_s < 0;
  if (sites_first) {
    if (!write_sites(site_writer, sites, site_count)) return 3;
    dds_wait_for_acks(site_writer, DDS_SECS(5));
  }
  fprintf(stderr,
          "cyclone gateway: %ld plots of %d radars on %s, domain %d, rate %g plots/s%s, sites %s\n",
          plot_count, site_count, plot_topic_name, o.domain, o.rate, batched ? " (batched)" : "",
          sites_first ? "first" : "delayed");

  const int64_t shift_ns = o.time_origin_now ? wall_ns() - rows[0].plot.time_ns : 0;
  const int64_t start_ns = monotonic_ns();
  const int64_t sites_due_ns = start_ns + (int64_t)(o.sites_delay_s * 1e9);
  int64_t sites_written_ns = sites_first ? start_ns : 0;
  long adsb_sent = 0;
  for (long i = 0; i < plot_count; ++i) {
    if (!sites_written_ns && monotonic_ns() >= sites_due_ns) {
      if ((batched && !flush_batches(plot_writer)) || !write_sites(site_writer, sites, site_count))
        return 3;
      sites_written_ns = monotonic_ns();
    }
    if (o.rate > 0) {
      const int64_t due_ns = start_ns + (int64_t)((double)i / o.rate * 1e9);
      /* Batches gather what falls due within 2 ms; what is due goes out
       * before the pause. */
      if (!batched) {
        sleep_until(due_ns);
      } else if (due_ns > monotonic_ns() + DDS_MSECS(2)) {
        if (!flush_batches(plot_writer)) return 3;
        sleep_until(due_ns);
      }
    }
    /* The ADS-B reports up to this plot's time, before it. */
    for (; adsb_sent < adsb_count && adsb[adsb_sent].time_s <= rows[i].time_s; ++adsb_sent) {
      adsb[adsb_sent].report.time_ns += shift_ns;
      if (!write_sample(adsb_writer, &adsb[adsb_sent].report)) return 3;
    }
    rows[i].plot.time_ns += shift_ns;
    if (batched) {
      if (!add_to_batch(plot_writer, &rows[i], &o)) return 3;
    } else if (!write_sample(plot_writer, &rows[i].plot)) {
      return 3;
    }
  }
  if (batched && !flush_batches(plot_writer)) return 3;
  for (; adsb_sent < adsb_count; ++adsb_sent) {
    adsb[adsb_sent].report.time_ns += shift_ns;
    if (!write_sample(adsb_writer, &adsb[adsb_sent].report)) return 3;
  }
  const int64_t sent_ns = monotonic_ns();
  if (!sites_written_ns) {
    sleep_until(sites_due_ns);
    if (!write_sites(site_writer, sites, site_count)) return 3;
    sites_written_ns = monotonic_ns();
  }
  dds_return_t acknowledged = dds_wait_for_acks(plot_writer, DDS_SECS(10));
  if (acknowledged == DDS_RETCODE_OK && adsb_writer > 0) {
    acknowledged = dds_wait_for_acks(adsb_writer, DDS_SECS(10));
  }
  dds_wait_for_acks(site_writer, DDS_SECS(5));
  const double elapsed_s = (double)(sent_ns - start_ns) * 1e-9;
  fprintf(stderr, "cyclone gateway: sent %ld plots in %.3f s (%.0f plots/s)", plot_count, elapsed_s,
          elapsed_s > 0 ? (double)plot_count / elapsed_s : 0.0);
  if (batched) {
    fprintf(stderr, " in %" PRIu64 " batches", batches_written);
  }
  if (adsb_count > 0) fprintf(stderr, ", %ld ADS-B reports", adsb_sent);
  fprintf(stderr, ", %" PRIu64 " writes retried; ", write_retries);
  if (sites_first) {
    fprintf(stderr, "sites before the first plot");
  } else {
    fprintf(stderr, "sites %.3f s after the first plot",
            (double)(sites_written_ns - start_ns) * 1e-9);
  }
  fprintf(stderr, "%s\n",
          acknowledged == DDS_RETCODE_OK ? "" : "; not every plot or report acknowledged");
  /* Retransmissions, and late joiners of radbias/sites, need the writers a
   * little longer. */
  dds_sleepfor((dds_duration_t)(o.linger_s * 1e9));
  dds_delete(participant);
  free(rows);
  free(adsb);
  return acknowledged == DDS_RETCODE_OK ? 0 : 4;
}
